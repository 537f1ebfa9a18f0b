# cmake -DDIR=folder -DCOUNT=n -P CountFiles.cmake: DIR holds exactly COUNT PNG files and no
# leftover temporary folder (DIR.part) exists.
file(GLOB pngs "${DIR}/*.png")
list(LENGTH pngs n)
if(NOT n EQUAL COUNT)
    message(FATAL_ERROR "${DIR}: ${n} PNG files, expected ${COUNT}")
endif()
if(EXISTS "${DIR}.part")
    message(FATAL_ERROR "${DIR}.part was left behind")
endif()
message(STATUS "${DIR}: ${n} PNG files")
