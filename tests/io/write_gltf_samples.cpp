// Writes the glTF files that tests/io/validate_gltf.mjs feeds to the Khronos glTF validator:
// every layout (.gltf + .bin, embedded .gltf, .glb), with and without colour, with and without
// the head node; and one deliberately broken file (expect-error-*.gltf) so the check can fail.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "coif/io/gltf.h"
#include "sample_strands.h"

namespace fs = std::filesystem;
using namespace coif;
using namespace coif::io;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_FOLDER\n", argv[0]);
    return 2;
  }
  const fs::path out = argv[1];
  fs::remove_all(out);
  fs::create_directories(out);
  const test::SampleMesh head = test::sample_head();
  // The same head with explicit (deliberately unnormalised) normals: the writer must normalise.
  std::vector<glm::vec3> normals;
  for (const glm::vec3& p : head.positions) normals.push_back(3.0f * (p - glm::vec3(0.0f, 1.0f, 0.0f)));

  struct Sample {
    const char* file;
    bool color;
    int head;  // 0 none, 1 computed normals, 2 given normals
    GltfBuffers buffers;
  } samples[] = {
      {"hair.gltf", false, 0, GltfBuffers::SeparateBin},
      {"hair_embedded.gltf", false, 0, GltfBuffers::Embedded},
      {"hair.glb", false, 0, GltfBuffers::SeparateBin},
      {"hair_color.glb", true, 0, GltfBuffers::SeparateBin},
      {"hair_color.gltf", true, 0, GltfBuffers::SeparateBin},
      {"hair_head.glb", false, 1, GltfBuffers::SeparateBin},
      {"hair_head_color.gltf", true, 2, GltfBuffers::SeparateBin},
      {"hair_head_embedded.gltf", true, 1, GltfBuffers::Embedded},
      {"one_strand.glb", false, 0, GltfBuffers::SeparateBin},
  };
  for (const Sample& s : samples) {
    ExportOptions o;
    o.gltf_buffers = s.buffers;
    if (s.head == 1) o.head = head.view();
    if (s.head == 2) o.head = MeshView{head.positions, head.triangles, normals};
    const Strands hair = test::sample_strands(std::string(s.file) == "one_strand.glb" ? 1 : 23, s.color);
    Status w = write_gltf(hair, out / s.file, o);
    if (!w) {
      std::fprintf(stderr, "%s\n", w.error().message.c_str());
      return 1;
    }
    std::printf("wrote %s\n", (out / s.file).c_str());
  }

  // Negative control: POSITION without min/max must be an error for the validator.
  std::ifstream in(out / "hair_embedded.gltf");
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(ss.str());
  for (auto& a : j["accessors"]) {
    a.erase("min");
    a.erase("max");
  }
  std::ofstream(out / "expect-error-no-bounds.gltf") << j.dump(2);
  return 0;
}
