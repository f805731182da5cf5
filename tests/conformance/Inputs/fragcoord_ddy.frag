#version 450
// gl_FragCoord and dFdy of v, read through access chains (glslang), for peer/glsl_fragcoord_opengl.cg.
layout(location = 2) in vec2 uv;
layout(location = 0) out vec4 color;
void main() { color = vec4(gl_FragCoord.x, gl_FragCoord.y, dFdy(uv.y), 1.0); }
