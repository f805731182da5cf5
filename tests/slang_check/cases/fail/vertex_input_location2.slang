#version 450
// A third vertex attribute at location 2: RetroArch feeds only Position (0)
// and TexCoord (1).

layout(set = 0, binding = 0, std140) uniform UBO
{
   mat4 MVP;
} global;

#pragma stage vertex
layout(location = 0) in vec4 Position;
layout(location = 1) in vec2 TexCoord;
layout(location = 2) in vec4 Color;
layout(location = 0) out vec2 vTexCoord;
layout(location = 1) out vec4 vColor;

void main()
{
   gl_Position = global.MVP * Position;
   vTexCoord = TexCoord;
   vColor = Color;
}

#pragma stage fragment
layout(location = 0) in vec2 vTexCoord;
layout(location = 1) in vec4 vColor;
layout(location = 0) out vec4 FragColor;
layout(set = 0, binding = 1) uniform sampler2D Source;

void main()
{
   FragColor = texture(Source, vTexCoord) * vColor;
}
