#version 450
// Pass 1 of two_pass.slangp: reads pass 0 by its alias (Horizontal), the
// untouched input (Original), the lookup texture Palette, and pass 0's
// output of the previous frame by alias (HorizontalFeedback).
#include "two_pass_common.inc"

layout(push_constant) uniform Push
{
   vec4 HorizontalSize;
   vec4 PaletteSize;
   vec4 OriginalSize;
   int FrameDirection;
} params;

#pragma stage vertex
layout(location = 0) in vec4 Position;
layout(location = 1) in vec2 TexCoord;
layout(location = 0) out vec2 vTexCoord;
layout(location = 1) out float vScale;

void main()
{
   gl_Position = global.MVP * Position;
   vTexCoord = TexCoord;
   vScale = params.OriginalSize.x * params.HorizontalSize.z;
}

#pragma stage fragment
layout(location = 0) in vec2 vTexCoord;
layout(location = 1) in float vScale;
layout(location = 0) out vec4 FragColor;
layout(set = 0, binding = 1) uniform sampler2D Horizontal;
layout(set = 0, binding = 2) uniform sampler2D Original;
layout(set = 0, binding = 3) uniform sampler2D Palette;
layout(set = 0, binding = 4) uniform sampler2D HorizontalFeedback;

void main()
{
   vec4 blurred = texture(Horizontal, vTexCoord);
   vec4 original = texture(Original, vTexCoord);
   float index = dot(mix(original, blurred, global.Sharpness).rgb, vec3(0.299, 0.587, 0.114));
   vec4 mapped = texture(Palette, vec2(index, 0.5 * params.PaletteSize.w));
   vec4 previous = texture(HorizontalFeedback, vTexCoord);
   float dir = float(params.FrameDirection);
   FragColor = mix(mapped, previous, 0.1 * vScale * dir * global.OutputSize.z);
}
