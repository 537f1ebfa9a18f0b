# cmake -DDIR=folder -DCOUNT=n -P CountFiles.cmake: DIR holds exactly COUNT PNG files and no
# leftover temporary folder (DIR.XXXXXX.part, or DIR.part from older builds) exists.
file(GLOB pngs "${DIR}/*.png")
list(LENGTH pngs n)
if(NOT n EQUAL COUNT)
    message(FATAL_ERROR "${DIR}: ${n} PNG files, expected ${COUNT}")
endif()
file(GLOB parts "${DIR}.part" "${DIR}.*.part")
if(parts)
    message(FATAL_ERROR "${parts} was left behind")
endif()
message(STATUS "${DIR}: ${n} PNG files")
