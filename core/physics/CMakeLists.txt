# telar_physics: the simulation. C++20 + Eigen only: no Qt header may be reachable here.
add_library(telar_physics SHARED
    BendingSet.cpp
    Cantilever.cpp
    ClothBuilder.cpp
    ClothContact.cpp
    ClothIntersections.cpp
    Colliders.cpp
    ConstraintColoring.cpp
    CylinderCollider.cpp
    Drape.cpp
    Fabric.cpp
    Force.cpp
    ImplicitEuler.cpp
    Integrators.cpp
    Normals.cpp
    Parallel.cpp
    ShapeColliders.cpp
    SpringSet.cpp
    StandardForces.cpp
    StrainLimiter.cpp
    StretchHierarchy.cpp
    World.cpp
    XpbdSolver.cpp
)
target_include_directories(telar_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(telar_physics PUBLIC Eigen3::Eigen)
set_target_properties(telar_physics PROPERTIES POSITION_INDEPENDENT_CODE ON
    INSTALL_RPATH "") # needs only system libraries: no RUNPATH at all
telar_target_defaults(telar_physics)
if(OpenMP_CXX_FOUND)
    target_link_libraries(telar_physics PUBLIC OpenMP::OpenMP_CXX)
    target_compile_definitions(telar_physics PUBLIC TELAR_HAVE_OPENMP)
endif()
install(TARGETS telar_physics LIBRARY DESTINATION ${TELAR_LIB_INSTALL_DIR})
