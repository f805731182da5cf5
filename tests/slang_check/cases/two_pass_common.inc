// Shared by both passes of two_pass.slangp: the UBO and a parameter that
// both passes declare (RetroArch accepts the duplicate: it is identical).
layout(set = 0, binding = 0, std140) uniform UBO
{
   mat4 MVP;
   vec4 OutputSize;
   float Sharpness;
} global;

#pragma parameter Sharpness "Sharpness" 0.5 0.0 1.0 0.1
