// The batch wrapper glslang compiles around C6E3v_keyFrame (the seed source is
// also valid HLSL, prepended to this file): the same interface as cgvk's
// compute form (VertexOutputMode::Compute), so one runtime runs both modules
// with the same reflection. Bindings follow cgvk's: inputs 1-4 in parameter
// order (texel buffers), outputs 5-7 (storage buffers), the uniform block at
// 0 with the same std140 offsets. Like cgvk's, an invocation past the end
// computes the last vertex again and only the stores are behind the branch.
cbuffer Globals : register(b0) { float keyFrameBlendU; row_major float4x4 modelViewProjU; };
struct Batch { uint vertexCount; };
[[vk::push_constant]] ConstantBuffer<Batch> batch;
[[vk::binding(1)]] Buffer<float4> inPositionA;
[[vk::binding(2)]] Buffer<float4> inPositionB;
[[vk::binding(3)]] Buffer<float4> inColor;
[[vk::binding(4)]] Buffer<float2> inTexCoord;
[[vk::binding(5)]] RWStructuredBuffer<float4> outPosition;
[[vk::binding(6)]] RWStructuredBuffer<float2> outTexCoord;
[[vk::binding(7)]] RWStructuredBuffer<float4> outColor;
[numthreads(64, 1, 1)]
void batchMain(uint3 id : SV_DispatchThreadID) {
  uint i = min(id.x, batch.vertexCount - 1);
  float4 p;
  float2 t;
  float4 c;
  C6E3v_keyFrame(inPositionA[i].xyz, inPositionB[i].xyz, inColor[i], inTexCoord[i], p, t, c, keyFrameBlendU,
                 modelViewProjU);
  if (id.x < batch.vertexCount) {
    outPosition[i] = p;
    outTexCoord[i] = t;
    outColor[i] = c;
  }
}
