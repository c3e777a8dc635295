# Force kernels. Private: nothing here is installed as a header. One object per ISA, each with its
# own flags; the rest of the build stays at the baseline -march.
add_library(dem_kernels STATIC passes_reference.cpp passes_sse2.cpp passes_avx2.cpp passes_avx512.cpp dispatch.cpp)
set_source_files_properties(passes_sse2.cpp PROPERTIES COMPILE_OPTIONS "-msse2")
set_source_files_properties(passes_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
set_source_files_properties(passes_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mavx512cd;-mavx512dq;-mavx512bw;-mavx512vl;-mfma")
target_include_directories(dem_kernels PRIVATE ${PROJECT_SOURCE_DIR}/kernels ${PROJECT_SOURCE_DIR}/core/include)  # dem/contact_models.hpp
target_link_libraries(dem_kernels PRIVATE $<BUILD_INTERFACE:xsimd>)
