#version 450
// The initial value 3.0 is outside the parameter's range [0, 2].

layout(set = 0, binding = 0, std140) uniform UBO
{
   mat4 MVP;
   float Strength;
} global;

#pragma parameter Strength "Strength" 3.0 0.0 2.0 0.1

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
   FragColor = texture(Source, vTexCoord) * global.Strength;
}
