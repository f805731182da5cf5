#version 450
// A push-constant block of 144 bytes (MVP plus five vec4): RetroArch holds
// push constants to Vulkan's minimum of 128 bytes.

layout(push_constant) uniform Push
{
   mat4 MVP;
   vec4 SourceSize;
   vec4 OriginalSize;
   vec4 OutputSize;
   vec4 FinalViewportSize;
   vec4 PassOutputSize0;
} params;

#pragma stage vertex
layout(location = 0) in vec4 Position;
layout(location = 1) in vec2 TexCoord;
layout(location = 0) out vec2 vTexCoord;

void main()
{
   gl_Position = params.MVP * Position;
   vTexCoord = TexCoord * params.SourceSize.xy * params.OriginalSize.zw;
}

#pragma stage fragment
layout(location = 0) in vec2 vTexCoord;
layout(location = 0) out vec4 FragColor;
layout(set = 0, binding = 1) uniform sampler2D Source;

void main()
{
   FragColor = texture(Source, vTexCoord * params.OutputSize.xy * params.FinalViewportSize.zw);
}
