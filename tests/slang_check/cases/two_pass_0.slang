#version 450
// Pass 0 of two_pass.slangp: a horizontal blur into a float framebuffer.
#include "two_pass_common.inc"

layout(push_constant) uniform Push
{
   vec4 SourceSize;
   float BlurWidth;
} params;

#pragma parameter BlurWidth "Blur width" 1.0 0.0 4.0

#pragma stage vertex
layout(location = 0) in vec4 Position;
layout(location = 1) in vec2 TexCoord;
layout(location = 0) out vec2 vTexCoord;

void main()
{
   gl_Position = global.MVP * Position;
   vTexCoord = TexCoord;
}

#pragma stage fragment
layout(location = 0) in vec2 vTexCoord;
layout(location = 0) out vec4 FragColor;
layout(set = 0, binding = 1) uniform sampler2D Source;

void main()
{
   vec2 dx = vec2(params.SourceSize.z * params.BlurWidth, 0.0);
   vec4 sum = texture(Source, vTexCoord - dx) + texture(Source, vTexCoord) + texture(Source, vTexCoord + dx);
   FragColor = mix(texture(Source, vTexCoord), sum / 3.0, global.Sharpness);
}
