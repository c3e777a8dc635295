# Force kernels. Private: nothing here is installed as a header.
add_library(dem_kernels STATIC
  contact_pass_reference.cpp)
target_include_directories(dem_kernels PRIVATE ${PROJECT_SOURCE_DIR}/kernels ${PROJECT_SOURCE_DIR}/core/src
                           ${PROJECT_SOURCE_DIR}/core/include)
target_link_libraries(dem_kernels PRIVATE $<BUILD_INTERFACE:xsimd>)
