coif_add_stage(imaging
  SOURCES
    image.cpp
    oiio_write.cpp
    orientation_field.cpp
    hair_mask.cpp
    orientation_field_io.cpp
    synthetic_hair.cpp
    orient_command.cpp
  PUBLIC_DEPS coif::core glm::glm
  PRIVATE_DEPS OpenImageIO::OpenImageIO OpenEXR::OpenEXRCore ${OpenCV_LIBS})
