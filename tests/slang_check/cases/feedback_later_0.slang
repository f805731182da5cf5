#version 450
// Pass 0 of feedback_later.slangp blends in the previous frame's output of
// pass 1 through pass 1's alias: valid, but only RetroArch's Vulkan and
// glcore drivers know a later pass's alias (a warning).

layout(push_constant) uniform Push
{
   mat4 MVP;
   vec4 FinalFeedbackSize;
} params;

#pragma stage vertex
layout(location = 0) in vec4 Position;
layout(location = 1) in vec2 TexCoord;
layout(location = 0) out vec2 vTexCoord;

void main()
{
   gl_Position = params.MVP * Position;
   vTexCoord = TexCoord;
}

#pragma stage fragment
layout(location = 0) in vec2 vTexCoord;
layout(location = 0) out vec4 FragColor;
layout(set = 0, binding = 0) uniform sampler2D Source;
layout(set = 0, binding = 1) uniform sampler2D FinalFeedback;

void main()
{
   vec2 texel = params.FinalFeedbackSize.zw;
   FragColor = mix(texture(Source, vTexCoord), texture(FinalFeedback, vTexCoord + 0.0 * texel), 0.25);
}
