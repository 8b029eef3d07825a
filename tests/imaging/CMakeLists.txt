coif_add_test(imaging_tests
  SOURCES
    image_test.cpp
    orientation_field_test.cpp
    orientation_field_io_test.cpp
    synthetic_hair_test.cpp
    orient_command_test.cpp
    hair_mask_test.cpp
  LIBS coif::imaging OpenImageIO::OpenImageIO ${OpenCV_LIBS})
