// history.cg in RetroArch's GLSL conventions: PrevTexture, Prev5Texture and
// Prev6Texture side by side.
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

uniform vec2 TextureSize;
uniform vec2 InputSize;
uniform sampler2D PrevTexture;
uniform sampler2D Prev5Texture;
uniform sampler2D Prev6Texture;
COMPAT_VARYING vec4 TEX0;

void main()
{
   float across = TEX0.x * TextureSize.x / InputSize.x;
   vec3 colour = across < 1.0 / 3.0 ? COMPAT_TEXTURE(PrevTexture, TEX0.xy).rgb
               : across < 2.0 / 3.0 ? COMPAT_TEXTURE(Prev5Texture, TEX0.xy).rgb
               : COMPAT_TEXTURE(Prev6Texture, TEX0.xy).rgb;
   FragColor = vec4(colour, 1.0);
}
#endif
