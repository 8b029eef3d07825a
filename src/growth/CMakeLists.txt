# The growth stage: follicles on the scalp, strands traced through the orientation field.
coif_add_stage(growth
  SOURCES scalar_map.cpp follicles.cpp resample.cpp grow.cpp growth_settings.cpp tie_routing.cpp
  PUBLIC_DEPS coif::core coif::head coif::field coif::volume coif::project glm::glm
  PRIVATE_DEPS coif::imaging fmt::fmt)
