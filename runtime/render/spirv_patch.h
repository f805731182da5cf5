// Small rewrites of compiled modules that rendering needs and the compiler
// does not do: the OpenGL depth convention, and moving a program's
// descriptors to another set so that a vertex and a fragment program
// (both compiled to set 0) can share one pipeline layout.
#pragma once

#include <spirv/unified1/spirv.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cgvk::render {

// Before every store to the Position built-in, replaces z by (z + w) / 2,
// which maps OpenGL's clip volume -w <= z <= w onto Vulkan's 0 <= z <= w
// (Vulkan 1.3, 27.1 "Primitive Clipping"; OpenGL 4.6, 13.7). Throws
// cgvk::Error if Position is written any other way than one whole store.
std::vector<uint32_t> remapClipDepth(const std::vector<uint32_t>& words);

// Rewrites every DescriptorSet decoration from `from` to `to`.
std::vector<uint32_t> moveDescriptorSet(const std::vector<uint32_t>& words, uint32_t from, uint32_t to);

}  // namespace cgvk::render

namespace cgvk::render {
// The name of the module's first entry point (OpEntryPoint).
std::string entryPointName(const std::vector<uint32_t>& words);
}  // namespace cgvk::render

#include <set>

namespace cgvk::render {
// Turns vertex outputs at locations not in `consumed` into private
// variables, so that a program writing more varyings than its fragment
// partner reads links without the validation layer's OutputNotConsumed
// warning. An output reached through an access chain is left alone.
std::vector<uint32_t> privatizeOutputs(const std::vector<uint32_t>& words, const std::set<uint32_t>& consumed);
}  // namespace cgvk::render

namespace cgvk::render {
// The number of components of each Location-decorated variable of `storage`
// (Input or Output) that the first entry point lists in its interface, by
// location; a matrix or array counts 0 (it is never widened).
std::map<uint32_t, uint32_t> interfaceComponents(const std::vector<uint32_t>& words, spv::StorageClass storage);

// Gives each fragment input the width `written[location]` (what the vertex
// module writes there) and, at its loads, the declared width back: a wider
// input's missing y and z read as 0 and w as 1 (OpenGL 4.6, 11.1.2.1;
// Vulkan leaves them undefined), a narrower one keeps the first components
// (without VK_KHR_maintenance4 the validation layer warns about the
// unread ones). Throws cgvk::Error if such an input is read other than by
// whole loads or by constant-index access chains within both widths.
std::vector<uint32_t> fitFragmentInputs(const std::vector<uint32_t>& words,
                                        const std::map<uint32_t, uint32_t>& written);
}  // namespace cgvk::render

namespace cgvk::render {
// OpenGL's window coordinates for a fragment module drawn with
// ClipConvention::OpenGL (the negative-height viewport that shows OpenGL's
// picture): every read of FragCoord gets y = height - y, the row counted
// from the bottom with the pixel centre at +0.5 as OpenGL's gl_FragCoord
// (origin lower left), and every OpDPdy/Fine/Coarse is negated, so that ddy
// of a quantity growing upwards on screen is positive. The height comes
// from a 4-byte push constant at offset 0 that the module then declares
// (`*pushesHeight` tells; the pipeline pushes the target's height). Throws
// cgvk::Error where FragCoord is read other than by whole loads or
// constant-index access chains.
std::vector<uint32_t> openGLWindowY(const std::vector<uint32_t>& words, bool* pushesHeight);
}  // namespace cgvk::render
