#version 450
// Declares Brightness again, with another minimum than single.slang's
// (0.0 here, 0.5 there): RetroArch rejects differing duplicates.

layout(set = 0, binding = 0, std140) uniform UBO
{
   mat4 MVP;
   float Brightness;
} global;

#pragma parameter Brightness "Brightness" 1.0 0.0 2.0 0.05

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
   FragColor = texture(Source, vTexCoord) * global.Brightness;
}
