add_subdirectory(spheronizer spheronizer-build)
add_subdirectory(calibration calibration-build)
