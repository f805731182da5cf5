#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

struct Uniforms
{
    float keyFrameBlend;
    float4x4 modelViewProj;
};

struct C6E3v_keyFrame_out
{
    float4 out_oColor [[user(locn0)]];
    float2 out_oTexCoord [[user(locn2)]];
    float4 gl_Position [[position]];
};

struct C6E3v_keyFrame_in
{
    float3 in_positionA [[attribute(0)]];
    float4 in_color [[attribute(3)]];
    float2 in_texCoord [[attribute(8)]];
    float3 in_positionB [[attribute(9)]];
};

vertex C6E3v_keyFrame_out C6E3v_keyFrame(C6E3v_keyFrame_in in [[stage_in]], constant Uniforms& uniforms [[buffer(0)]])
{
    C6E3v_keyFrame_out out = {};
    out.gl_Position = float4(mix(in.in_positionA, in.in_positionB, float3(uniforms.keyFrameBlend)), 1.0) * uniforms.modelViewProj;
    out.out_oTexCoord = in.in_texCoord;
    out.out_oColor = in.in_color;
    return out;
}

