# The project document: plain structs (document.h), JSON reading/writing (nlohmann, private so
# the stages that include the document do not compile it), validation, undo history.
coif_add_stage(project
  SOURCES document.cpp project_read.cpp project_write.cpp validate.cpp history.cpp dirty.cpp
          param_schema.cpp
  PUBLIC_DEPS coif::core glm::glm
  PRIVATE_DEPS nlohmann_json::nlohmann_json fmt::fmt)
