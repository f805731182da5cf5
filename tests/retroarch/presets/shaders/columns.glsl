// columns.cg in RetroArch's GLSL conventions (pass 0 of twopass.glslp).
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
uniform vec2 OutputSize;
uniform sampler2D Texture;
COMPAT_VARYING vec4 TEX0;

void main()
{
   // RetroArch's textures may be larger than the picture in them:
   // TEX0 * TextureSize / InputSize runs over 0..1 either way.
   float column = floor(TEX0.x * TextureSize.x / InputSize.x * OutputSize.x);
   float shade = 1.0 - 0.25 * mod(column, 2.0);
   FragColor = vec4(COMPAT_TEXTURE(Texture, TEX0.xy).rgb * shade, 1.0);
}
#endif
