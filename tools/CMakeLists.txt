add_subdirectory(spheronizer spheronizer-build)
