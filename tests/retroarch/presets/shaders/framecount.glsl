// framecount.cg in RetroArch's GLSL conventions: the input at half
// strength, lifted by (FrameCount mod 10) / 20.
#if defined(VERTEX)

#if __VERSION__ >= 130
#define COMPAT_VARYING out
#define COMPAT_ATTRIBUTE in
#else
#define COMPAT_VARYING varying
#define COMPAT_ATTRIBUTE attribute
#endif

COMPAT_ATTRIBUTE vec4 VertexCoord;
COMPAT_ATTRIBUTE vec4 TexCoord;
COMPAT_VARYING vec4 TEX0;

uniform mat4 MVPMatrix;

void main()
{
   gl_Position = MVPMatrix * VertexCoord;
   TEX0.xy = TexCoord.xy;
}

#elif defined(FRAGMENT)

#if __VERSION__ >= 130
#define COMPAT_VARYING in
#define COMPAT_TEXTURE texture
out vec4 FragColor;
#else
#define COMPAT_VARYING varying
#define FragColor gl_FragColor
#define COMPAT_TEXTURE texture2D
#endif

#ifdef GL_ES
precision mediump float;
#endif

uniform int FrameCount;
uniform sampler2D Texture;
COMPAT_VARYING vec4 TEX0;

void main()
{
   float lift = mod(float(FrameCount), 10.0) / 20.0;
   FragColor = vec4(COMPAT_TEXTURE(Texture, TEX0.xy).rgb * 0.5 + lift, 1.0);
}
#endif
