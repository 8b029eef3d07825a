coif_add_stage(io
  SOURCES atomic_file.cpp cy_hair.cpp usc_data.cpp usd_curves.cpp gltf.cpp strands_io.cpp
          hair_sidecar.cpp
  PUBLIC_DEPS coif::core glm::glm
  PRIVATE_DEPS TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
