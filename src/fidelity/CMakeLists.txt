# The fidelity stage: scores a rebuilt groom against a ground-truth groom (issue #12), in 2D per
# rendered view and in 3D over the strands.
coif_add_stage(fidelity
  SOURCES metrics.cpp strand_distance.cpp cell_occupancy.cpp
  PUBLIC_DEPS coif::core glm::glm
  PRIVATE_DEPS fmt::fmt ${OpenCV_LIBS})
