// Checks the hair `coif build` made of the bundled example: the strand count the project asks
// for (at least 99% of it: roots in carved cells grow nothing), and no point inside the head or
// body (HeadModel::inside, CGAL Side_of_triangle_mesh).
// usage: example_hair_check HAIR.glb EXPECTED_STRANDS
#include <cstdio>
#include <cstdlib>

#include "coif/head/head_model.h"
#include "coif/io/strands_io.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: example_hair_check HAIR.glb EXPECTED_STRANDS\n");
    return 2;
  }
  auto strands = coif::io::read_strands(argv[1]);
  if (!strands) {
    std::fprintf(stderr, "%s\n", strands.error().message.c_str());
    return 1;
  }
  auto head = coif::head::HeadModel::canonical();
  if (!head) {
    std::fprintf(stderr, "%s\n", head.error().message.c_str());
    return 1;
  }
  const long expected = std::strtol(argv[2], nullptr, 10);
  long inside = 0;
  for (const auto& p : strands->positions)
    if (head->inside(glm::dvec3(p))) ++inside;
  std::printf("%s: %zu strands (expected %ld, at least 99%% of them), %zu points, %ld inside the head or body\n", argv[1],
              strands->strand_count(), expected, strands->point_count(), inside);
  // A root whose cell the photo hull carves (a photo shows no hair there) grows no strand, and
  // the build accounts for it by reason; more than 1% of the follicles lost would be a defect.
  const long got = static_cast<long>(strands->strand_count());
  return (got <= expected && got * 100 >= expected * 99 && inside == 0) ? 0 : 1;
}
