// The Cg runtime's buffers (cgCreateBuffer and friends, Cg 2.0; named
// uniform blocks, Cg 3.1): host bytes a program reads as its BUFFER[n]. A
// buffer is bound to a program's index with cgSetProgramBuffer, and a draw
// sends the bytes of each bound buffer that changed (sendBuffers).
#include <algorithm>
#include <cstring>

#include "capi/state.h"

namespace cgvk::capi {

namespace {

// Cg's buffers are numbered 0 to 15 in every profile here (the compiler's
// kMaxBuffers); each holds at most a uniform block's 65,536 bytes.
constexpr int kBufferIndexes = 16;
constexpr int kMaxBufferBytes = 65536;

// The first uniform leaf under `q` (itself, for a leaf), or null.
const Param* firstLeaf(const Param* q) {
  while (q && q->uniform < 0 && !q->children.empty()) q = q->children.front();
  return q && q->uniform >= 0 ? q : nullptr;
}

const UniformMember* memberOf(const Param* q) {
  const Param* leaf = firstLeaf(q);
  return leaf ? &leaf->program->reflection().uniforms[size_t(leaf->uniform)] : nullptr;
}

bool checkIndex(int index, Context* ctx) {
  if (index >= 0 && index < kBufferIndexes) return true;
  setError(CG_BUFFER_INDEX_OUT_OF_RANGE_ERROR,
           "buffer index " + std::to_string(index) + " is outside 0 to " + std::to_string(kBufferIndexes - 1), ctx);
  return false;
}

// Whether `size` bytes fit a buffer; `what` ends the message ("given").
bool checkSize(int size, Context* ctx, const char* what) {
  if (size >= 0 && size <= kMaxBufferBytes) return true;
  setError(CG_INVALID_VALUE_TYPE_ERROR,
           "a buffer holds 0 to " + std::to_string(kMaxBufferBytes) + " bytes; " + std::to_string(size) + " " + what, ctx);
  return false;
}

// The index of the buffer holding parameter `q`; -1, with the error
// recorded, for one outside buffers (or none).
int32_t bufferOf(Param* q) {
  if (!q) return -1;
  const UniformMember* m = memberOf(q);
  if (m && m->buffer >= 0) return m->buffer;
  setError(CG_INVALID_PARAMETER_ERROR, "parameter " + q->name + " is not in a buffer", q->program->context);
  return -1;
}

// A buffer to change: not mapped.
Buffer* writable(CGbuffer handle) {
  Buffer* b = findBuffer(handle);
  if (b && b->mapped) {
    setError(CG_BUFFER_ALREADY_MAPPED_ERROR, "the buffer is mapped: unmap it first", b->context);
    return nullptr;
  }
  return b;
}

}  // namespace

void destroyBuffer(Buffer* buffer) {
  Context* c = buffer->context;
  unregisterObject(buffer->handle);
  auto it = std::find_if(c->buffers.begin(), c->buffers.end(), [&](const auto& b) { return b.get() == buffer; });
  c->buffers.erase(it);
}

void sendBuffers(const Program& p, Stage stage, RenderProgram& render, Uploaded& held) {
  for (const UniformBuffer& info : p.reflection().buffers) {
    auto bound = p.buffers.find(info.index);
    if (bound == p.buffers.end()) continue;
    auto* b = static_cast<Buffer*>(peek(bound->second, Kind::Buffer));
    if (!b) continue;  // destroyed: the program keeps what it was last given
    std::pair<uintptr_t, uint64_t> now{b->handle, b->stamp};
    if (held.buffers[info.index] == now) continue;
    if (b->mapped) throw Error("buffer " + std::to_string(info.index) + " is mapped: unmap it before drawing");
    render.setBuffer(stage, info.index, b->bytes);
    held.buffers[info.index] = now;
  }
}

}  // namespace cgvk::capi

using namespace cgvk;
using namespace cgvk::capi;

extern "C" {

CGbuffer cgCreateBuffer(CGcontext context, int size, const void* data, CGbufferusage bufferUsage) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (!c || !checkSize(size, c, "asked for")) return nullptr;
  if (bufferUsage < CG_BUFFER_USAGE_STREAM_DRAW || bufferUsage > CG_BUFFER_USAGE_DYNAMIC_COPY) {
    setError(CG_INVALID_ENUMERANT_ERROR, "unknown buffer usage " + std::to_string(int(bufferUsage)), c);
    return nullptr;
  }
  auto b = std::make_unique<Buffer>();
  b->context = c;
  b->bytes.resize(size_t(size));
  if (data) std::memcpy(b->bytes.data(), data, size_t(size));
  b->stamp = nextStamp();
  b->handle = registerObject(Kind::Buffer, b.get());
  c->buffers.push_back(std::move(b));
  return toHandle(c->buffers.back().get());
}

CGbool cgIsBuffer(CGbuffer buffer) {
  Guard g(apiMutex());
  return peek(reinterpret_cast<uintptr_t>(buffer), Kind::Buffer) ? CG_TRUE : CG_FALSE;
}

void cgSetBufferData(CGbuffer buffer, int size, const void* data) {
  Guard g(apiMutex());
  Buffer* b = writable(buffer);
  if (!b || !checkSize(size, b->context, "given")) return;
  b->bytes.assign(size_t(size), std::byte{0});
  if (data) std::memcpy(b->bytes.data(), data, size_t(size));
  b->stamp = nextStamp();
}

void cgSetBufferSubData(CGbuffer buffer, int offset, int size, const void* data) {
  Guard g(apiMutex());
  Buffer* b = writable(buffer);
  if (!b) return;
  if (offset < 0 || size < 0 || size_t(offset) + size_t(size) > b->bytes.size()) {
    setError(CG_BUFFER_INDEX_OUT_OF_RANGE_ERROR,
             "bytes " + std::to_string(offset) + " to " + std::to_string(int64_t(offset) + size) +
                 " are outside the buffer's " + std::to_string(b->bytes.size()),
             b->context);
    return;
  }
  if (!data) {
    setError(CG_INVALID_POINTER_ERROR, "the data pointer is NULL", b->context);
    return;
  }
  std::memcpy(b->bytes.data() + offset, data, size_t(size));
  b->stamp = nextStamp();
}

void* cgMapBuffer(CGbuffer buffer, CGbufferaccess access) {
  Guard g(apiMutex());
  Buffer* b = writable(buffer);
  if (!b) return nullptr;
  if (access < CG_MAP_READ || access > CG_MAP_WRITE_NO_OVERWRITE) {
    setError(CG_INVALID_ENUMERANT_ERROR, "unknown map access " + std::to_string(int(access)), b->context);
    return nullptr;
  }
  b->mapped = true;
  return b->bytes.data();
}

void cgUnmapBuffer(CGbuffer buffer) {
  Guard g(apiMutex());
  Buffer* b = findBuffer(buffer);
  if (!b) return;
  b->mapped = false;
  b->stamp = nextStamp();  // whatever was written through the mapping is new
}

void cgDestroyBuffer(CGbuffer buffer) {
  Guard g(apiMutex());
  if (Buffer* b = findBuffer(buffer)) destroyBuffer(b);
}

int cgGetBufferSize(CGbuffer buffer) {
  Guard g(apiMutex());
  Buffer* b = findBuffer(buffer);
  return b ? int(b->bytes.size()) : -1;
}

void cgSetProgramBuffer(CGprogram program, int bufferIndex, CGbuffer buffer) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  if (!p || !checkIndex(bufferIndex, p->context)) return;
  if (!buffer) {
    p->buffers.erase(uint32_t(bufferIndex));
    return;
  }
  Buffer* b = findBuffer(buffer);
  if (!b) return;
  if (b->context != p->context) {
    setError(CG_INVALID_BUFFER_HANDLE_ERROR, "the buffer belongs to another context", p->context);
    return;
  }
  p->buffers[uint32_t(bufferIndex)] = b->handle;
}

CGbuffer cgGetProgramBuffer(CGprogram program, int bufferIndex) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  if (!p || !checkIndex(bufferIndex, p->context)) return nullptr;
  auto it = p->buffers.find(uint32_t(bufferIndex));
  if (it == p->buffers.end() || !peek(it->second, Kind::Buffer)) return nullptr;
  return reinterpret_cast<CGbuffer>(it->second);
}

int cgGetProgramBufferMaxSize(CGprofile) { return kMaxBufferBytes; }

int cgGetProgramBufferMaxIndex(CGprofile) { return kBufferIndexes; }

int cgGetParameterBufferIndex(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  const UniformMember* m = memberOf(q);
  return m ? m->buffer : -1;
}

int cgGetParameterBufferOffset(CGparameter param) {
  Guard g(apiMutex());
  const Param* leaf = firstLeaf(findParam(param));
  const UniformMember* m = memberOf(leaf);
  if (!m || m->buffer < 0) return -1;
  return int(m->offset + (leaf->element > 0 ? uint32_t(leaf->element) * m->arrayStride : 0));
}

CGparameter cgGetNamedProgramUniformBuffer(CGprogram program, const char* blockName) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  if (!p) return nullptr;
  if (!blockName) {
    setError(CG_INVALID_PARAMETER_ERROR, "the block name is NULL", p->context);
    return nullptr;
  }
  if (!ensureCompiled(*p)) return nullptr;
  const Reflection& r = p->reflection();
  for (const UniformBuffer& b : r.buffers) {
    if (b.name != blockName) continue;
    // The block's instance (or, for a block without one, its first member).
    for (Param* root : p->roots) {
      const UniformMember* m = memberOf(root);
      if (m && m->buffer == int32_t(b.index)) return toHandle(root);
    }
  }
  return nullptr;  // an unknown name, with no error, as cgGetNamedParameter
}

const char* cgGetUniformBufferBlockName(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  const int32_t index = bufferOf(q);
  return index < 0 ? nullptr : q->program->reflection().buffer(index)->name.c_str();
}

void cgSetUniformBufferParameter(CGparameter param, CGbuffer buffer) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (const int32_t index = bufferOf(q); index >= 0) cgSetProgramBuffer(toHandle(q->program), index, buffer);
}

CGbuffer cgGetUniformBufferParameter(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  const int32_t index = bufferOf(q);
  return index < 0 ? nullptr : cgGetProgramBuffer(toHandle(q->program), index);
}

}  // extern "C"
