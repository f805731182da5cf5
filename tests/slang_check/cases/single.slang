#version 450
// A valid single pass: a UBO with MVP and the output size, a push-constant
// block with the source size, the frame count and a parameter.

layout(set = 0, binding = 0, std140) uniform UBO
{
   mat4 MVP;
   vec4 OutputSize;
} global;

layout(push_constant) uniform Push
{
   vec4 SourceSize;
   uint FrameCount;
   float Brightness;
} params;

#pragma name Tint
#pragma format R8G8B8A8_UNORM
#pragma parameter Brightness "Brightness" 1.0 0.5 2.0 0.05

#pragma stage vertex
layout(location = 0) in vec4 Position;
layout(location = 1) in vec2 TexCoord;
layout(location = 0) out vec2 vTexCoord;
layout(location = 1) out vec2 vPixel;

void main()
{
   gl_Position = global.MVP * Position;
   vTexCoord = TexCoord;
   vPixel = TexCoord * global.OutputSize.xy;
}

#pragma stage fragment
layout(location = 0) in vec2 vTexCoord;
layout(location = 1) in vec2 vPixel;
layout(location = 0) out vec4 FragColor;
layout(set = 0, binding = 2) uniform sampler2D Source;

void main()
{
   vec4 color = texture(Source, vTexCoord) * params.Brightness;
   float pulse = float(params.FrameCount % 2u) * params.SourceSize.z;
   FragColor = vec4(color.rgb + pulse * 0.0 * vPixel.x, 1.0);
}
