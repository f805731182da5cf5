#version 450
// The vertex stage samples Source: samplers belong to the fragment stage.

layout(set = 0, binding = 0, std140) uniform UBO
{
   mat4 MVP;
} global;

layout(set = 0, binding = 1) uniform sampler2D Source;

#pragma stage vertex
layout(location = 0) in vec4 Position;
layout(location = 1) in vec2 TexCoord;
layout(location = 0) out vec2 vTexCoord;
layout(location = 1) out vec4 vCorner;

void main()
{
   gl_Position = global.MVP * Position;
   vTexCoord = TexCoord;
   vCorner = textureLod(Source, vec2(0.0), 0.0);
}

#pragma stage fragment
layout(location = 0) in vec2 vTexCoord;
layout(location = 1) in vec4 vCorner;
layout(location = 0) out vec4 FragColor;

void main()
{
   FragColor = texture(Source, vTexCoord) - vCorner;
}
