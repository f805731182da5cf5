#version 450
// Each stage declares its own UBO: SourceSize is at offset 64 in the vertex
// stage but at offset 0 in the fragment stage. RetroArch fills one buffer
// for both, so a member must sit at one offset.

#pragma stage vertex
layout(set = 0, binding = 0, std140) uniform UBO
{
   mat4 MVP;
   vec4 SourceSize;
} global;

layout(location = 0) in vec4 Position;
layout(location = 1) in vec2 TexCoord;
layout(location = 0) out vec2 vTexCoord;

void main()
{
   gl_Position = global.MVP * Position;
   vTexCoord = TexCoord + 0.5 * global.SourceSize.zw;
}

#pragma stage fragment
layout(set = 0, binding = 0, std140) uniform UBO
{
   vec4 SourceSize;
} global;

layout(location = 0) in vec2 vTexCoord;
layout(location = 0) out vec4 FragColor;
layout(set = 0, binding = 1) uniform sampler2D Source;

void main()
{
   FragColor = texture(Source, vTexCoord - 0.5 * global.SourceSize.zw);
}
