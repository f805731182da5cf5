#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

struct decal_out
{
    float4 out_return [[color(0)]];
};

struct decal_in
{
    float4 in_color [[user(locn0)]];
    float2 in_uv [[user(locn2)]];
};

fragment decal_out decal(decal_in in [[stage_in]], texture2d<float> decalMap [[texture(0)]], sampler decalMapSmplr [[sampler(0)]])
{
    decal_out out = {};
    out.out_return = in.in_color * decalMap.sample(decalMapSmplr, in.in_uv);
    return out;
}

