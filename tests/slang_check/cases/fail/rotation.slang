#version 450
// Uses Rotation, a uniform RetroArch added after 1.14 (in 1.15).

layout(set = 0, binding = 0, std140) uniform UBO
{
   mat4 MVP;
   uint Rotation;
} global;

#pragma stage vertex
layout(location = 0) in vec4 Position;
layout(location = 1) in vec2 TexCoord;
layout(location = 0) out vec2 vTexCoord;

void main()
{
   gl_Position = global.MVP * Position;
   vTexCoord = (global.Rotation % 2u) == 1u ? TexCoord.yx : TexCoord;
}

#pragma stage fragment
layout(location = 0) in vec2 vTexCoord;
layout(location = 0) out vec4 FragColor;
layout(set = 0, binding = 1) uniform sampler2D Source;

void main()
{
   FragColor = texture(Source, vTexCoord);
}
