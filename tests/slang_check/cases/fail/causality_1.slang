#version 450
// Pass 1 of causality.slangp reads PassOutput1, its own output: a pass
// may read only the outputs of earlier passes.

layout(set = 0, binding = 0, std140) uniform UBO
{
   mat4 MVP;
} global;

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
layout(set = 0, binding = 1) uniform sampler2D PassOutput0;
layout(set = 0, binding = 2) uniform sampler2D PassOutput1;

void main()
{
   FragColor = mix(texture(PassOutput0, vTexCoord), texture(PassOutput1, vTexCoord), 0.5);
}
