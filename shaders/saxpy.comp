#version 450
// y = a * x + y over a storage buffer: the smallest compute kernel that proves the device,
// the pipeline and the read-back all work (tests/render/vulkan_compute_test.cpp).
layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 0) readonly buffer X { float x[]; };
layout(std430, set = 0, binding = 1) buffer Y { float y[]; };
layout(push_constant) uniform Params { float a; uint n; } params;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < params.n) y[i] = params.a * x[i] + y[i];
}
