/*
 * Cg/cg.h: the Cg runtime API of NVIDIA's Cg Toolkit 3.1, over cgvk.
 *
 * Names, types, enumerant values and behaviour follow NVIDIA's runtime
 * reference, so that programs written against it compile unchanged: create a
 * context, create (compile) programs from source, look parameters up by name
 * or walk them, set uniform values, read errors with cgGetError. The profiles
 * are cgc's (see CGprofile): the SPIR-V ones, CG_PROFILE_SPIRVV ("spirvv"),
 * CG_PROFILE_SPIRVF ("spirvf"), CG_PROFILE_SPIRVG ("spirvg", geometry
 * programs), CG_PROFILE_SPIRVTC ("spirvtc", tessellation control) and
 * CG_PROFILE_SPIRVTE ("spirvte", tessellation evaluation), run on Vulkan;
 * the GLSL, HLSL and MSL ones and NVIDIA's OpenGL names make text, which
 * cgGL (Cg/cgGL.h) runs on OpenGL. Programs of different domains combine into one
 * (cgCombinePrograms, Cg 2). Running programs on Vulkan is Cg/cgVK.h's
 * part, as OpenGL was cgGL.h's.
 *
 * Misuse never crashes: a NULL, destroyed or foreign handle, a wrong type or
 * an unknown name records a CG_*_ERROR (read it with cgGetError) and the call
 * returns a neutral value (NULL, 0, CG_FALSE, "" as documented per function).
 *
 * Plain C99; also compiles as C++. See docs/runtime.md.
 */
#ifndef CGVK_CG_H
#define CGVK_CG_H

#define CG_VERSION_NUM 3100

#ifndef CG_API
# if defined(__GNUC__) && __GNUC__ >= 4
#  define CG_API __attribute__((visibility("default")))
# else
#  define CG_API
# endif
#endif
#ifndef CGENTRY
# define CGENTRY
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef int CGbool;
#define CG_FALSE ((CGbool)0)
#define CG_TRUE ((CGbool)1)

/* Opaque handles. cgvk never hands out a pointer to memory: a handle is a
 * number looked up in a registry, so a stale one is detected, not followed. */
typedef struct _CGcontext *CGcontext;
typedef struct _CGprogram *CGprogram;
typedef struct _CGparameter *CGparameter;
typedef struct _CGbuffer *CGbuffer;
typedef struct _CGeffect *CGeffect;
typedef struct _CGtechnique *CGtechnique;
typedef struct _CGpass *CGpass;
typedef struct _CGstate *CGstate;
typedef struct _CGstateassignment *CGstateassignment;
typedef struct _CGannotation *CGannotation;

/* Parameter and value types (NVIDIA's values). */
typedef enum {
  CG_UNKNOWN_TYPE = 0, CG_STRUCT = 1, CG_ARRAY = 2, CG_TYPELESS_STRUCT = 3,
  CG_TYPE_START_ENUM = 1024,
  CG_HALF = 1025, CG_HALF1 = 1090, CG_HALF2 = 1026, CG_HALF3 = 1027, CG_HALF4 = 1028,
  CG_HALF1x1 = 1029, CG_HALF1x2 = 1030, CG_HALF1x3 = 1031, CG_HALF1x4 = 1032,
  CG_HALF2x1 = 1033, CG_HALF2x2 = 1034, CG_HALF2x3 = 1035, CG_HALF2x4 = 1036,
  CG_HALF3x1 = 1037, CG_HALF3x2 = 1038, CG_HALF3x3 = 1039, CG_HALF3x4 = 1040,
  CG_HALF4x1 = 1041, CG_HALF4x2 = 1042, CG_HALF4x3 = 1043, CG_HALF4x4 = 1044,
  CG_FLOAT = 1045, CG_FLOAT1 = 1091, CG_FLOAT2 = 1046, CG_FLOAT3 = 1047, CG_FLOAT4 = 1048,
  CG_FLOAT1x1 = 1049, CG_FLOAT1x2 = 1050, CG_FLOAT1x3 = 1051, CG_FLOAT1x4 = 1052,
  CG_FLOAT2x1 = 1053, CG_FLOAT2x2 = 1054, CG_FLOAT2x3 = 1055, CG_FLOAT2x4 = 1056,
  CG_FLOAT3x1 = 1057, CG_FLOAT3x2 = 1058, CG_FLOAT3x3 = 1059, CG_FLOAT3x4 = 1060,
  CG_FLOAT4x1 = 1061, CG_FLOAT4x2 = 1062, CG_FLOAT4x3 = 1063, CG_FLOAT4x4 = 1064,
  CG_SAMPLER1D = 1065, CG_SAMPLER2D = 1066, CG_SAMPLER3D = 1067, CG_SAMPLERRECT = 1068,
  CG_SAMPLERCUBE = 1069, CG_SAMPLER1DARRAY = 1138, CG_SAMPLER2DARRAY = 1139,
  CG_FIXED = 1070, CG_FIXED1 = 1092, CG_FIXED2 = 1071, CG_FIXED3 = 1072, CG_FIXED4 = 1073,
  CG_FIXED1x1 = 1074, CG_FIXED1x2 = 1075, CG_FIXED1x3 = 1076, CG_FIXED1x4 = 1077,
  CG_FIXED2x1 = 1078, CG_FIXED2x2 = 1079, CG_FIXED2x3 = 1080, CG_FIXED2x4 = 1081,
  CG_FIXED3x1 = 1082, CG_FIXED3x2 = 1083, CG_FIXED3x3 = 1084, CG_FIXED3x4 = 1085,
  CG_FIXED4x1 = 1086, CG_FIXED4x2 = 1087, CG_FIXED4x3 = 1088, CG_FIXED4x4 = 1089,
  CG_INT = 1093, CG_INT1 = 1094, CG_INT2 = 1095, CG_INT3 = 1096, CG_INT4 = 1097,
  CG_INT1x1 = 1098, CG_INT1x2 = 1099, CG_INT1x3 = 1100, CG_INT1x4 = 1101,
  CG_INT2x1 = 1102, CG_INT2x2 = 1103, CG_INT2x3 = 1104, CG_INT2x4 = 1105,
  CG_INT3x1 = 1106, CG_INT3x2 = 1107, CG_INT3x3 = 1108, CG_INT3x4 = 1109,
  CG_INT4x1 = 1110, CG_INT4x2 = 1111, CG_INT4x3 = 1112, CG_INT4x4 = 1113,
  CG_BOOL = 1114, CG_BOOL1 = 1115, CG_BOOL2 = 1116, CG_BOOL3 = 1117, CG_BOOL4 = 1118,
  CG_BOOL1x1 = 1119, CG_BOOL1x2 = 1120, CG_BOOL1x3 = 1121, CG_BOOL1x4 = 1122,
  CG_BOOL2x1 = 1123, CG_BOOL2x2 = 1124, CG_BOOL2x3 = 1125, CG_BOOL2x4 = 1126,
  CG_BOOL3x1 = 1127, CG_BOOL3x2 = 1128, CG_BOOL3x3 = 1129, CG_BOOL3x4 = 1130,
  CG_BOOL4x1 = 1131, CG_BOOL4x2 = 1132, CG_BOOL4x3 = 1133, CG_BOOL4x4 = 1134,
  CG_STRING = 1135, CG_PROGRAM_TYPE = 1136, CG_TEXTURE = 1137, CG_SAMPLER = 1143,
  CG_DOUBLE = 1145, CG_DOUBLE1 = 1146, CG_DOUBLE2 = 1147, CG_DOUBLE3 = 1148, CG_DOUBLE4 = 1149,
  CG_DOUBLE1x1 = 1150, CG_DOUBLE1x2 = 1151, CG_DOUBLE1x3 = 1152, CG_DOUBLE1x4 = 1153,
  CG_DOUBLE2x1 = 1154, CG_DOUBLE2x2 = 1155, CG_DOUBLE2x3 = 1156, CG_DOUBLE2x4 = 1157,
  CG_DOUBLE3x1 = 1158, CG_DOUBLE3x2 = 1159, CG_DOUBLE3x3 = 1160, CG_DOUBLE3x4 = 1161,
  CG_DOUBLE4x1 = 1162, CG_DOUBLE4x2 = 1163, CG_DOUBLE4x3 = 1164, CG_DOUBLE4x4 = 1165,
  CG_UINT = 1250, CG_UINT1 = 1251, CG_UINT2 = 1252, CG_UINT3 = 1253, CG_UINT4 = 1254,
  CG_UINT1x1 = 1255, CG_UINT1x2 = 1256, CG_UINT1x3 = 1257, CG_UINT1x4 = 1258,
  CG_UINT2x1 = 1259, CG_UINT2x2 = 1260, CG_UINT2x3 = 1261, CG_UINT2x4 = 1262,
  CG_UINT3x1 = 1263, CG_UINT3x2 = 1264, CG_UINT3x3 = 1265, CG_UINT3x4 = 1266,
  CG_UINT4x1 = 1267, CG_UINT4x2 = 1268, CG_UINT4x3 = 1269, CG_UINT4x4 = 1270,
  CG_BUFFER = 1319, CG_UNIFORMBUFFER = 1320
} CGtype;

/* Where a parameter lives (NVIDIA's values; the subset cgvk reports).
 * Varyings report the resource named by their semantic (TEXCOORD1 ->
 * CG_TEXCOORD1), uniforms CG_C (the uniform block; the resource index is the
 * 16-byte slot), samplers CG_TEXUNIT0 + binding. */
typedef enum {
  CG_TEXUNIT0 = 2048, CG_TEXUNIT15 = 2063,
  CG_ATTR0 = 2113, CG_ATTR15 = 2128,
  CG_C = 2178,
  CG_TEX0 = 2179, CG_TEX1 = 2180, CG_TEX2 = 2181, CG_TEX3 = 2192, CG_TEX4 = 2193,
  CG_TEX5 = 2194, CG_TEX6 = 2195, CG_TEX7 = 2196,
  CG_HPOS = 2243, CG_COL0 = 2245, CG_COL1 = 2246, CG_COL2 = 2247, CG_COL3 = 2248,
  CG_PSIZ = 2309, CG_CLP0 = 2310, CG_CLP5 = 2315,
  CG_WPOS = 2373,
  CG_POSITION0 = 2437, CG_POSITION15 = 2452,
  CG_DIFFUSE0 = 2501,
  CG_TANGENT0 = 2565, CG_TANGENT15 = 2580,
  CG_SPECULAR0 = 2629,
  CG_BLENDINDICES0 = 2693, CG_BLENDINDICES15 = 2708,
  CG_COLOR0 = 2757, CG_COLOR1 = 2758, CG_COLOR2 = 2759, CG_COLOR3 = 2760, CG_COLOR15 = 2772,
  CG_PSIZE0 = 2821, CG_PSIZE15 = 2836,
  CG_BINORMAL0 = 2885, CG_BINORMAL15 = 2900,
  CG_FOG0 = 2917, CG_FOG15 = 2932,
  CG_DEPTH0 = 2933, CG_DEPTH15 = 2948,
  CG_BLENDWEIGHT0 = 3028, CG_BLENDWEIGHT15 = 3043,
  CG_NORMAL0 = 3092, CG_NORMAL15 = 3107,
  CG_FOGCOORD = 3156,
  CG_TEXCOORD0 = 3220, CG_TEXCOORD1 = 3221, CG_TEXCOORD2 = 3222, CG_TEXCOORD3 = 3223,
  CG_TEXCOORD4 = 3224, CG_TEXCOORD5 = 3225, CG_TEXCOORD6 = 3226, CG_TEXCOORD7 = 3227,
  CG_TEXCOORD15 = 3235,
  CG_TESSFACTOR = 3255,
  CG_UNDEFINED = 3256,
  CG_FACE = 4410, CG_INSTANCEID = 4412, CG_VERTEXID = 4414
} CGresource;

/* Profiles. NVIDIA's values for NVIDIA's names; cgvk's own from 7300.
 * cgvk compiles every profile through SPIR-V: the SPIR-V profiles run on
 * Vulkan (Cg/cgVK.h), the GLSL, HLSL and MSL ones are SPIRV-Cross's text
 * (cgGetProgramString's CG_COMPILED_PROGRAM). NVIDIA's OpenGL assembly
 * profiles (arbvp1, vp40, gp4fp, ...) compile as the GLSL profile of their
 * stage (glslv, glslf, glslg, glsltc, glslte), which cgGL drives. NVIDIA's
 * Direct3D profiles (vs_*, ps_*, ...) are CG_PROFILE_UNKNOWN's: cgvk has no
 * Direct3D runtime. */
typedef enum {
  CG_PROFILE_UNKNOWN = 6145,
  CG_PROFILE_VP20 = 6146, CG_PROFILE_FP20 = 6147, CG_PROFILE_VP30 = 6148, CG_PROFILE_FP30 = 6149,
  CG_PROFILE_ARBVP1 = 6150, CG_PROFILE_FP40 = 6151, CG_PROFILE_ARBFP1 = 7000, CG_PROFILE_VP40 = 7001,
  CG_PROFILE_GLSLV = 7007, CG_PROFILE_GLSLF = 7008, CG_PROFILE_GLSLG = 7016,
  CG_PROFILE_GP4FP = 7010, CG_PROFILE_GP4VP = 7011, CG_PROFILE_GP4GP = 7012,
  CG_PROFILE_GPU_FP = 7010, CG_PROFILE_GPU_VP = 7011, CG_PROFILE_GPU_GP = 7012, /* gp4's old names */
  CG_PROFILE_GP5FP = 7017, CG_PROFILE_GP5VP = 7018, CG_PROFILE_GP5GP = 7019,
  CG_PROFILE_GP5TCP = 7020, CG_PROFILE_GP5TEP = 7021,
  CG_PROFILE_HLSLV = 6158, CG_PROFILE_HLSLF = 6166,
  CG_PROFILE_SPIRVV = 7300, /* SPIR-V vertex shader for Vulkan (cgvk) */
  CG_PROFILE_SPIRVF = 7301, /* SPIR-V fragment shader for Vulkan (cgvk) */
  CG_PROFILE_SPIRVG = 7302, /* SPIR-V geometry shader for Vulkan (cgvk) */
  CG_PROFILE_SPIRVTC = 7303, /* SPIR-V tessellation control shader for Vulkan (cgvk) */
  CG_PROFILE_SPIRVTE = 7304, /* SPIR-V tessellation evaluation shader for Vulkan (cgvk) */
  CG_PROFILE_GLSLTC = 7305, /* GLSL tessellation control shader (cgvk) */
  CG_PROFILE_GLSLTE = 7306, /* GLSL tessellation evaluation shader (cgvk) */
  CG_PROFILE_MSLV = 7307,   /* Metal vertex function (cgvk) */
  CG_PROFILE_MSLF = 7308    /* Metal fragment function (cgvk) */
} CGprofile;

/* The stage a profile (and so a program) belongs to (NVIDIA's values). */
typedef enum {
  CG_UNKNOWN_DOMAIN = 0, CG_FIRST_DOMAIN = 1, CG_VERTEX_DOMAIN = 1, CG_FRAGMENT_DOMAIN = 2,
  CG_GEOMETRY_DOMAIN = 3, CG_TESSELLATION_CONTROL_DOMAIN = 4, CG_TESSELLATION_EVALUATION_DOMAIN = 5
} CGdomain;

typedef enum {
  CG_NO_ERROR = 0, CG_COMPILER_ERROR = 1, CG_INVALID_PARAMETER_ERROR = 2,
  CG_INVALID_PROFILE_ERROR = 3, CG_PROGRAM_LOAD_ERROR = 4, CG_PROGRAM_BIND_ERROR = 5,
  CG_PROGRAM_NOT_LOADED_ERROR = 6, CG_UNSUPPORTED_GL_EXTENSION_ERROR = 7,
  CG_INVALID_VALUE_TYPE_ERROR = 8, CG_NOT_MATRIX_PARAM_ERROR = 9,
  CG_INVALID_ENUMERANT_ERROR = 10, CG_NOT_4x4_MATRIX_ERROR = 11, CG_FILE_READ_ERROR = 12,
  CG_FILE_WRITE_ERROR = 13, CG_NVPARSE_ERROR = 14, CG_MEMORY_ALLOC_ERROR = 15,
  CG_INVALID_CONTEXT_HANDLE_ERROR = 16, CG_INVALID_PROGRAM_HANDLE_ERROR = 17,
  CG_INVALID_PARAM_HANDLE_ERROR = 18, CG_UNKNOWN_PROFILE_ERROR = 19, CG_VAR_ARG_ERROR = 20,
  CG_INVALID_DIMENSION_ERROR = 21, CG_ARRAY_PARAM_ERROR = 22, CG_OUT_OF_ARRAY_BOUNDS_ERROR = 23,
  CG_CONFLICTING_TYPES_ERROR = 24, CG_CONFLICTING_PARAMETER_TYPES_ERROR = 25,
  CG_PARAMETER_IS_NOT_SHARED_ERROR = 26, CG_INVALID_PARAMETER_VARIABILITY_ERROR = 27,
  CG_CANNOT_DESTROY_PARAMETER_ERROR = 28, CG_NOT_ROOT_PARAMETER_ERROR = 29,
  CG_PARAMETERS_DO_NOT_MATCH_ERROR = 30, CG_IS_NOT_PROGRAM_PARAMETER_ERROR = 31,
  CG_INVALID_PARAMETER_TYPE_ERROR = 32, CG_PARAMETER_IS_NOT_RESIZABLE_ARRAY_ERROR = 33,
  CG_INVALID_SIZE_ERROR = 34, CG_BIND_CREATES_CYCLE_ERROR = 35,
  CG_ARRAY_TYPES_DO_NOT_MATCH_ERROR = 36, CG_ARRAY_DIMENSIONS_DO_NOT_MATCH_ERROR = 37,
  CG_ARRAY_HAS_WRONG_DIMENSION_ERROR = 38, CG_TYPE_IS_NOT_DEFINED_IN_PROGRAM_ERROR = 39,
  CG_INVALID_EFFECT_HANDLE_ERROR = 40, CG_INVALID_STATE_HANDLE_ERROR = 41,
  CG_INVALID_STATE_ASSIGNMENT_HANDLE_ERROR = 42, CG_INVALID_PASS_HANDLE_ERROR = 43,
  CG_INVALID_ANNOTATION_HANDLE_ERROR = 44, CG_INVALID_TECHNIQUE_HANDLE_ERROR = 45,
  CG_INVALID_PARAMETER_HANDLE_ERROR = 46, CG_STATE_ASSIGNMENT_TYPE_MISMATCH_ERROR = 47,
  CG_INVALID_FUNCTION_HANDLE_ERROR = 48, CG_INVALID_TECHNIQUE_ERROR = 49,
  CG_INVALID_POINTER_ERROR = 50, CG_NOT_ENOUGH_DATA_ERROR = 51,
  CG_NON_NUMERIC_PARAMETER_ERROR = 52, CG_ARRAY_SIZE_MISMATCH_ERROR = 53,
  CG_CANNOT_SET_NON_UNIFORM_PARAMETER_ERROR = 54, CG_DUPLICATE_NAME_ERROR = 55,
  CG_INVALID_OBJ_HANDLE_ERROR = 56, CG_INVALID_BUFFER_HANDLE_ERROR = 57,
  CG_BUFFER_INDEX_OUT_OF_RANGE_ERROR = 58, CG_BUFFER_ALREADY_MAPPED_ERROR = 59,
  CG_BUFFER_UPDATE_NOT_ALLOWED_ERROR = 60, CG_GLSLG_UNCOMBINED_LOAD_ERROR = 61
} CGerror;

typedef enum {
  CG_UNKNOWN = 4096, CG_IN = 4097, CG_OUT = 4098, CG_INOUT = 4099, CG_MIXED = 4100,
  CG_VARYING = 4101, CG_UNIFORM = 4102, CG_CONSTANT = 4103,
  CG_PROGRAM_SOURCE = 4104, CG_PROGRAM_ENTRY = 4105, CG_COMPILED_PROGRAM = 4106,
  CG_PROGRAM_PROFILE = 4107, CG_GLOBAL = 4108, CG_PROGRAM = 4109, CG_DEFAULT = 4110,
  CG_ERROR = 4111, CG_SOURCE = 4112, CG_OBJECT = 4113, CG_COMPILE_MANUAL = 4114,
  CG_COMPILE_IMMEDIATE = 4115, CG_COMPILE_LAZY = 4116, CG_CURRENT = 4117,
  CG_LITERAL = 4118, CG_VERSION = 4119, CG_ROW_MAJOR = 4120, CG_COLUMN_MAJOR = 4121,
  CG_FRAGMENT = 4122, CG_VERTEX = 4123, CG_POINT = 4124, CG_LINE = 4125, CG_LINE_ADJ = 4126,
  CG_TRIANGLE = 4127, CG_TRIANGLE_ADJ = 4128, CG_POINT_OUT = 4129, CG_LINE_OUT = 4130,
  CG_TRIANGLE_OUT = 4131, CG_IMMEDIATE_PARAMETER_SETTING = 4132, CG_DEFERRED_PARAMETER_SETTING = 4133,
  CG_PATCH = 4152
} CGenum;

typedef enum {
  CG_PARAMETERCLASS_UNKNOWN = 0, CG_PARAMETERCLASS_SCALAR = 1, CG_PARAMETERCLASS_VECTOR = 2,
  CG_PARAMETERCLASS_MATRIX = 3, CG_PARAMETERCLASS_STRUCT = 4, CG_PARAMETERCLASS_ARRAY = 5,
  CG_PARAMETERCLASS_SAMPLER = 6, CG_PARAMETERCLASS_OBJECT = 7
} CGparameterclass;

typedef void (*CGerrorCallbackFunc)(void);
typedef void (*CGerrorHandlerFunc)(CGcontext context, CGerror error, void *appdata);

/* Errors. The error state is per thread: cgGetError reads the calling
 * thread's last error and clears it. The callback and handler are global and
 * run on the thread that made the failing call. */
CG_API CGerror CGENTRY cgGetError(void);
CG_API CGerror CGENTRY cgGetFirstError(void);
CG_API const char *CGENTRY cgGetErrorString(CGerror error);
/* The last error with the details of what failed; clears it like cgGetError. */
CG_API const char *CGENTRY cgGetLastErrorString(CGerror *error);
CG_API void CGENTRY cgSetErrorCallback(CGerrorCallbackFunc func);
CG_API CGerrorCallbackFunc CGENTRY cgGetErrorCallback(void);
CG_API void CGENTRY cgSetErrorHandler(CGerrorHandlerFunc func, void *data);
CG_API CGerrorHandlerFunc CGENTRY cgGetErrorHandler(void **data);
CG_API const char *CGENTRY cgGetString(CGenum sname);

/* Contexts. */
CG_API CGcontext CGENTRY cgCreateContext(void);
CG_API void CGENTRY cgDestroyContext(CGcontext context);
CG_API CGbool CGENTRY cgIsContext(CGcontext context);
/* The compiler's messages from the context's last compile; NULL before one. */
CG_API const char *CGENTRY cgGetLastListing(CGcontext context);
/* CG_COMPILE_IMMEDIATE (default), CG_COMPILE_MANUAL or CG_COMPILE_LAZY. */
CG_API void CGENTRY cgSetAutoCompile(CGcontext context, CGenum autoCompileMode);
CG_API CGenum CGENTRY cgGetAutoCompile(CGcontext context);
/* CG_IMMEDIATE_PARAMETER_SETTING (default) or CG_DEFERRED_PARAMETER_SETTING.
 * Either way a value set reaches the device by the next draw (cgVK reads the
 * values at each draw; cgGL sends them to a bound program as they are set);
 * cgUpdateProgramParameters sends a program's values now, as NVIDIA's
 * deferred mode asks before a draw (docs/runtime.md). */
CG_API void CGENTRY cgSetParameterSettingMode(CGcontext context, CGenum parameterSettingMode);
CG_API CGenum CGENTRY cgGetParameterSettingMode(CGcontext context);
CG_API void CGENTRY cgUpdateProgramParameters(CGprogram program);

/* Programs. `args` holds cgc options (-DNAME=V, -Idir, -O2, ...) and ends
 * with NULL; an entry of NULL means "main". */
CG_API CGprogram CGENTRY cgCreateProgram(CGcontext context, CGenum program_type, const char *program,
                                         CGprofile profile, const char *entry, const char **args);
CG_API CGprogram CGENTRY cgCreateProgramFromFile(CGcontext context, CGenum program_type,
                                                 const char *program_file, CGprofile profile,
                                                 const char *entry, const char **args);
CG_API void CGENTRY cgDestroyProgram(CGprogram program);
CG_API CGbool CGENTRY cgIsProgram(CGprogram program);
CG_API void CGENTRY cgCompileProgram(CGprogram program);
CG_API CGbool CGENTRY cgIsProgramCompiled(CGprogram program);
/* CG_PROGRAM_SOURCE, CG_PROGRAM_ENTRY, CG_PROGRAM_PROFILE, or
 * CG_COMPILED_PROGRAM (cgc's listing header and the SPIR-V disassembly). */
CG_API const char *CGENTRY cgGetProgramString(CGprogram program, CGenum pname);
CG_API CGprofile CGENTRY cgGetProgramProfile(CGprogram program);
CG_API CGcontext CGENTRY cgGetProgramContext(CGprogram program);
CG_API CGprogram CGENTRY cgGetFirstProgram(CGcontext context);
CG_API CGprogram CGENTRY cgGetNextProgram(CGprogram current);

/* Domains, geometry and tessellation programs (Cg 2, Cg 3).
 * cgGetProgramDomain: the domain of the program's profile
 * (CG_UNKNOWN_DOMAIN for a combined program): CG_VERTEX_DOMAIN,
 * CG_FRAGMENT_DOMAIN, CG_GEOMETRY_DOMAIN, CG_TESSELLATION_CONTROL_DOMAIN
 * (spirvtc) or CG_TESSELLATION_EVALUATION_DOMAIN (spirvte).
 * cgGetProgramInput: CG_VERTEX or CG_FRAGMENT, a geometry program's input
 * primitive (CG_POINT, CG_LINE, CG_LINE_ADJ, CG_TRIANGLE, CG_TRIANGLE_ADJ),
 * or CG_PATCH for a tessellation program; cgGetProgramOutput: CG_VERTEX,
 * CG_FRAGMENT, CG_POINT_OUT, CG_LINE_OUT, CG_TRIANGLE_OUT, CG_PATCH for a
 * tessellation control program, and for an evaluation program the
 * primitives its tessellator makes (CG_TRIANGLE_OUT for QUADS and
 * TRIANGLES, CG_LINE_OUT for ISOLINES, CG_POINT_OUT in point mode);
 * CG_UNKNOWN for a combined or uncompiled program. cgSetProgramOutputVertices sets the most vertices a
 * geometry program emits (cgc's -po Vertices=N; -1: what the compiler
 * finds), compiling it again if it was compiled; cgGetProgramOutputVertices
 * returns the count set, or -1. Either on another program:
 * CG_INVALID_PROGRAM_HANDLE_ERROR for a bad handle, CG_INVALID_PROFILE_ERROR
 * for a program that is not a geometry program. */
CG_API CGdomain CGENTRY cgGetProgramDomain(CGprogram program);
CG_API CGdomain CGENTRY cgGetProfileDomain(CGprofile profile);
CG_API CGenum CGENTRY cgGetProgramInput(CGprogram program);
CG_API CGenum CGENTRY cgGetProgramOutput(CGprogram program);
CG_API void CGENTRY cgSetProgramOutputVertices(CGprogram program, int vertices);
CG_API int CGENTRY cgGetProgramOutputVertices(CGprogram program);

/* Combined programs: one program of each of 2 to 5 domains (vertex,
 * tessellation control, tessellation evaluation, geometry, fragment) of
 * one context, kept as copies (the programs given
 * may be destroyed after), each with the uniform values, bindings and
 * textures its original had. Domain programs are read and set through
 * cgGetProgramDomainProgram; cgGetNamedParameter on the combined program
 * finds a name in the first domain that declares it in draw order (vertex,
 * tessellation control, tessellation evaluation, geometry, fragment). Draw
 * one with cgVKDrawPrograms. Errors: CG_INVALID_DIMENSION_ERROR for n not
 * 2 to 5,
 * CG_INVALID_PARAMETER_ERROR for a NULL list, two programs of one domain,
 * programs of different contexts or a combined program among them,
 * CG_INVALID_PROGRAM_HANDLE_ERROR for a bad handle, and cgCreateProgram's
 * compile errors for an uncompiled program that does not compile. A domain
 * program goes with its combined program (cgDestroyProgram on it:
 * CG_INVALID_PARAMETER_ERROR). cgGetNumProgramDomains is 1 for any other
 * program, whose domain 0 is itself. */
CG_API CGprogram CGENTRY cgCombinePrograms(int n, const CGprogram *exeList);
CG_API CGprogram CGENTRY cgCombinePrograms2(const CGprogram exe1, const CGprogram exe2);
CG_API CGprogram CGENTRY cgCombinePrograms3(const CGprogram exe1, const CGprogram exe2, const CGprogram exe3);
CG_API CGprogram CGENTRY cgCombinePrograms4(const CGprogram exe1, const CGprogram exe2, const CGprogram exe3,
                                            const CGprogram exe4);
CG_API CGprogram CGENTRY cgCombinePrograms5(const CGprogram exe1, const CGprogram exe2, const CGprogram exe3,
                                            const CGprogram exe4, const CGprogram exe5);
CG_API int CGENTRY cgGetNumProgramDomains(CGprogram program);
CG_API CGprofile CGENTRY cgGetProgramDomainProfile(CGprogram program, int index);
CG_API CGprogram CGENTRY cgGetProgramDomainProgram(CGprogram program, int index);

/* Effects (CgFX, .cgfx files; docs/effects.md). cgCreateEffect reads the
 * effect (`args`: cgc's -D and -I, ending with NULL); a file that does not
 * read gives NULL with CG_COMPILER_ERROR and the reader's messages in
 * cgGetLastListing. The programs of its compile statements are compiled
 * when a technique is validated or a pass's program is first asked for;
 * they belong to the effect (cgDestroyEffect destroys them; cgDestroyProgram
 * on one: CG_INVALID_PARAMETER_ERROR). cgValidateTechnique compiles every
 * program of the technique's passes and is CG_TRUE when all compile (a
 * compile that fails records CG_COMPILER_ERROR with its listing) and no
 * pass assigns a state Vulkan cannot express (the state table's Refused
 * states, docs/effects.md: fixed-function lighting, fog, alpha test, ...;
 * cgGetLastListing then names each pass, state and why);
 * cgIsTechniqueValidated tells the last validation's result.
 * cgGetPassProgram gives the pass's program of CG_VERTEX_DOMAIN,
 * CG_FRAGMENT_DOMAIN or CG_GEOMETRY_DOMAIN (NULL if it has none; another
 * domain: CG_INVALID_ENUMERANT_ERROR), a program of the ordinary program API
 * (parameters, cgVKDrawPrograms); it may be uncompiled where its compile
 * failed. Bad handles: CG_INVALID_CONTEXT_HANDLE_ERROR,
 * CG_INVALID_EFFECT_HANDLE_ERROR, CG_INVALID_TECHNIQUE_HANDLE_ERROR,
 * CG_INVALID_PASS_HANDLE_ERROR; a NULL name or source:
 * CG_INVALID_PARAMETER_ERROR. */
CG_API CGeffect CGENTRY cgCreateEffect(CGcontext context, const char *code, const char **args);
CG_API CGeffect CGENTRY cgCreateEffectFromFile(CGcontext context, const char *filename, const char **args);
CG_API void CGENTRY cgDestroyEffect(CGeffect effect);
CG_API CGcontext CGENTRY cgGetEffectContext(CGeffect effect);
CG_API CGbool CGENTRY cgIsEffect(CGeffect effect);
CG_API CGeffect CGENTRY cgGetFirstEffect(CGcontext context);
CG_API CGeffect CGENTRY cgGetNextEffect(CGeffect effect);
CG_API CGtechnique CGENTRY cgGetFirstTechnique(CGeffect effect);
CG_API CGtechnique CGENTRY cgGetNextTechnique(CGtechnique tech);
CG_API CGtechnique CGENTRY cgGetNamedTechnique(CGeffect effect, const char *name);
CG_API const char *CGENTRY cgGetTechniqueName(CGtechnique tech);
CG_API CGbool CGENTRY cgIsTechnique(CGtechnique tech);
CG_API CGbool CGENTRY cgValidateTechnique(CGtechnique tech);
CG_API CGbool CGENTRY cgIsTechniqueValidated(CGtechnique tech);
CG_API CGeffect CGENTRY cgGetTechniqueEffect(CGtechnique tech);
CG_API CGpass CGENTRY cgGetFirstPass(CGtechnique tech);
CG_API CGpass CGENTRY cgGetNamedPass(CGtechnique tech, const char *name);
CG_API CGpass CGENTRY cgGetNextPass(CGpass pass);
CG_API CGbool CGENTRY cgIsPass(CGpass pass);
CG_API const char *CGENTRY cgGetPassName(CGpass pass);
CG_API CGtechnique CGENTRY cgGetPassTechnique(CGpass pass);
CG_API CGprogram CGENTRY cgGetPassProgram(CGpass pass, CGdomain domain);
/* cgSetPassState makes the pass the current one of its context: its state
 * assignments are evaluated now, with the effect parameters' current
 * values, into the render state cgVKDrawPass draws with (starting from
 * OpenGL's initial state), and its effect samplers' sampler_state blocks
 * are applied (cgSetSamplerState). cgResetPassState ends it: the context
 * has no current pass and the state is OpenGL's initial one again. A
 * technique not validated yet is validated first; one that fails:
 * CG_INVALID_TECHNIQUE_ERROR (the listing names why). cgResetPassState of a
 * pass that is not current does nothing. Bad handles:
 * CG_INVALID_PASS_HANDLE_ERROR. */
CG_API void CGENTRY cgSetPassState(CGpass pass);
CG_API void CGENTRY cgResetPassState(CGpass pass);
/* Effect parameters: the effect's uniform globals of numeric and sampler
 * types, in file order (string and texture globals, and arrays of samplers
 * or structs, are not offered), with their semantics and defaults. Every
 * parameter call works on them (cgGetParameterProgram gives NULL). They are
 * shared: a value or texture set on one is given to the uniform or sampler
 * of that name of each of the effect's programs, now and when one is
 * compiled later; a value set on a program's own parameter stays that
 * program's. cgGetEffectParameterBySemantic compares without case. */
CG_API CGparameter CGENTRY cgGetFirstEffectParameter(CGeffect effect);
CG_API CGparameter CGENTRY cgGetNamedEffectParameter(CGeffect effect, const char *name);
CG_API CGparameter CGENTRY cgGetEffectParameterBySemantic(CGeffect effect, const char *semantic);
CG_API CGeffect CGENTRY cgGetParameterEffect(CGparameter param);
/* Annotations of effect parameters, techniques and passes, in file order.
 * A getter answers for the annotation's declared type: floats for float,
 * half and fixed types, ints for int types, CGbools for bool types, the
 * string for string (`float UIMin = 0;` holds the float 0); another type's
 * getter gives NULL with *nvalues 0. An effect read from a file has no
 * annotations of its own (cgGetFirstEffectAnnotation: NULL); a program's
 * parameters have none. Errors: CG_INVALID_ANNOTATION_HANDLE_ERROR, a NULL
 * name or nvalues CG_INVALID_PARAMETER_ERROR, and the owner's handle error. */
CG_API CGannotation CGENTRY cgGetFirstParameterAnnotation(CGparameter param);
CG_API CGannotation CGENTRY cgGetNamedParameterAnnotation(CGparameter param, const char *name);
CG_API CGannotation CGENTRY cgGetFirstTechniqueAnnotation(CGtechnique tech);
CG_API CGannotation CGENTRY cgGetNamedTechniqueAnnotation(CGtechnique tech, const char *name);
CG_API CGannotation CGENTRY cgGetFirstPassAnnotation(CGpass pass);
CG_API CGannotation CGENTRY cgGetNamedPassAnnotation(CGpass pass, const char *name);
CG_API CGannotation CGENTRY cgGetFirstEffectAnnotation(CGeffect effect);
CG_API CGannotation CGENTRY cgGetNamedEffectAnnotation(CGeffect effect, const char *name);
CG_API CGannotation CGENTRY cgGetNextAnnotation(CGannotation ann);
CG_API CGbool CGENTRY cgIsAnnotation(CGannotation ann);
CG_API const char *CGENTRY cgGetAnnotationName(CGannotation ann);
CG_API CGtype CGENTRY cgGetAnnotationType(CGannotation ann);
CG_API const char *CGENTRY cgGetStringAnnotationValue(CGannotation ann);
CG_API const float *CGENTRY cgGetFloatAnnotationValues(CGannotation ann, int *nvalues);
CG_API const int *CGENTRY cgGetIntAnnotationValues(CGannotation ann, int *nvalues);
CG_API const CGbool *CGENTRY cgGetBoolAnnotationValues(CGannotation ann, int *nvalues);
/* State assignments of passes and of effect samplers' sampler_state blocks,
 * in file order; cgGetNamed... compare the state's name without case, as
 * the format does. A CGstate is the context's, one per state name (pass and
 * sampler states apart); its type is the state table's (CG_BOOL, CG_INT2,
 * CG_FLOAT4, CG_FLOAT4x4, CG_PROGRAM_TYPE, CG_SAMPLER, CG_TEXTURE;
 * CG_UNKNOWN_TYPE for a state outside the table). Values are evaluated
 * with the effect parameters' current values (`DepthFunc = myFunc;` follows
 * myFunc); enumerants give their OpenGL or Direct3D numbers. A getter of
 * another type: NULL, 0 values, CG_STATE_ASSIGNMENT_TYPE_MISMATCH_ERROR.
 * cgGetProgramStateAssignmentValue gives the pass's program (made as by
 * cgGetPassProgram; NULL for `= NULL`); cgGetTextureStateAssignmentValue
 * gives NULL (texture globals are no parameters). cgSetSamplerState
 * applies a sampler's states to its sampling, as cgVKSetSamplerState would:
 * MinFilter's filter and mipmaps, MagFilter's filter, MipFilter's mipmaps,
 * each axis's wrap mode (WrapS or AddressU, WrapT or AddressV, WrapR or
 * AddressW), BorderColor where it is one of Vulkan's fixed borders
 * (0,0,0,0), (0,0,0,1), (1,1,1,1), and gives it to the effect's programs.
 * Errors: CG_INVALID_STATE_ASSIGNMENT_HANDLE_ERROR,
 * CG_INVALID_STATE_HANDLE_ERROR, a NULL name or nvalues
 * CG_INVALID_PARAMETER_ERROR, a non-sampler to cgSetSamplerState
 * CG_INVALID_PARAMETER_TYPE_ERROR. */
CG_API CGstateassignment CGENTRY cgGetFirstStateAssignment(CGpass pass);
CG_API CGstateassignment CGENTRY cgGetNamedStateAssignment(CGpass pass, const char *name);
CG_API CGstateassignment CGENTRY cgGetNextStateAssignment(CGstateassignment sa);
CG_API CGbool CGENTRY cgIsStateAssignment(CGstateassignment sa);
CG_API CGpass CGENTRY cgGetStateAssignmentPass(CGstateassignment sa);
CG_API CGparameter CGENTRY cgGetSamplerStateAssignmentParameter(CGstateassignment sa);
CG_API CGstate CGENTRY cgGetStateAssignmentState(CGstateassignment sa);
CG_API CGstate CGENTRY cgGetSamplerStateAssignmentState(CGstateassignment sa);
CG_API int CGENTRY cgGetStateAssignmentIndex(CGstateassignment sa);
CG_API const float *CGENTRY cgGetFloatStateAssignmentValues(CGstateassignment sa, int *nvalues);
CG_API const int *CGENTRY cgGetIntStateAssignmentValues(CGstateassignment sa, int *nvalues);
CG_API const CGbool *CGENTRY cgGetBoolStateAssignmentValues(CGstateassignment sa, int *nvalues);
CG_API const char *CGENTRY cgGetStringStateAssignmentValue(CGstateassignment sa);
CG_API CGprogram CGENTRY cgGetProgramStateAssignmentValue(CGstateassignment sa);
CG_API CGparameter CGENTRY cgGetSamplerStateAssignmentValue(CGstateassignment sa);
CG_API CGparameter CGENTRY cgGetTextureStateAssignmentValue(CGstateassignment sa);
CG_API CGbool CGENTRY cgIsState(CGstate state);
CG_API const char *CGENTRY cgGetStateName(CGstate state);
CG_API CGtype CGENTRY cgGetStateType(CGstate state);
CG_API CGcontext CGENTRY cgGetStateContext(CGstate state);
CG_API CGstateassignment CGENTRY cgGetFirstSamplerStateAssignment(CGparameter param);
CG_API CGstateassignment CGENTRY cgGetNamedSamplerStateAssignment(CGparameter param, const char *name);
CG_API void CGENTRY cgSetSamplerState(CGparameter param);

/* Profiles. */
CG_API CGprofile CGENTRY cgGetProfile(const char *profile_string);
CG_API const char *CGENTRY cgGetProfileString(CGprofile profile);
CG_API CGbool CGENTRY cgIsProfileSupported(CGprofile profile);

/* Parameters: paths through structs and arrays ("light.eyePosition",
 * "lights[1].color"); NULL for an unknown name. */
CG_API CGparameter CGENTRY cgGetNamedParameter(CGprogram program, const char *name);
CG_API CGparameter CGENTRY cgGetNamedSubParameter(CGparameter param, const char *name);
CG_API CGparameter CGENTRY cgGetNamedStructParameter(CGparameter param, const char *name);
CG_API CGparameter CGENTRY cgGetFirstParameter(CGprogram program, CGenum name_space);
CG_API CGparameter CGENTRY cgGetNextParameter(CGparameter current);
CG_API CGparameter CGENTRY cgGetFirstLeafParameter(CGprogram program, CGenum name_space);
CG_API CGparameter CGENTRY cgGetNextLeafParameter(CGparameter current);
CG_API CGparameter CGENTRY cgGetFirstStructParameter(CGparameter param);
CG_API CGparameter CGENTRY cgGetArrayParameter(CGparameter aparam, int index);
CG_API int CGENTRY cgGetArrayDimension(CGparameter param);
CG_API int CGENTRY cgGetArraySize(CGparameter param, int dimension);
CG_API int CGENTRY cgGetArrayTotalSize(CGparameter param);
CG_API CGbool CGENTRY cgIsParameter(CGparameter param);
CG_API CGprogram CGENTRY cgGetParameterProgram(CGparameter param);
CG_API CGcontext CGENTRY cgGetParameterContext(CGparameter param);
CG_API const char *CGENTRY cgGetParameterName(CGparameter param);
CG_API const char *CGENTRY cgGetParameterSemantic(CGparameter param);
CG_API CGtype CGENTRY cgGetParameterType(CGparameter param);
CG_API CGtype CGENTRY cgGetParameterBaseType(CGparameter param);
CG_API CGparameterclass CGENTRY cgGetParameterClass(CGparameter param);
CG_API int CGENTRY cgGetParameterRows(CGparameter param);
CG_API int CGENTRY cgGetParameterColumns(CGparameter param);
CG_API CGenum CGENTRY cgGetParameterVariability(CGparameter param);
CG_API CGenum CGENTRY cgGetParameterDirection(CGparameter param);
CG_API CGresource CGENTRY cgGetParameterResource(CGparameter param);
CG_API unsigned long CGENTRY cgGetParameterResourceIndex(CGparameter param);
CG_API CGbool CGENTRY cgIsParameterReferenced(CGparameter param);
CG_API int CGENTRY cgGetParameterOrdinalNumber(CGparameter param);

/* Type, resource and enumerant names. */
CG_API const char *CGENTRY cgGetTypeString(CGtype type);
CG_API CGtype CGENTRY cgGetType(const char *type_string);
CG_API const char *CGENTRY cgGetResourceString(CGresource resource);
CG_API CGresource CGENTRY cgGetResource(const char *resource_string);
CG_API const char *CGENTRY cgGetEnumString(CGenum en);

/* Uniform values. Vector setters take 1-4 values (extra ones are ignored);
 * matrix setters take rows*columns values, row-major (r) or column-major (c). */
CG_API void CGENTRY cgSetParameter1f(CGparameter param, float x);
CG_API void CGENTRY cgSetParameter2f(CGparameter param, float x, float y);
CG_API void CGENTRY cgSetParameter3f(CGparameter param, float x, float y, float z);
CG_API void CGENTRY cgSetParameter4f(CGparameter param, float x, float y, float z, float w);
CG_API void CGENTRY cgSetParameter1d(CGparameter param, double x);
CG_API void CGENTRY cgSetParameter2d(CGparameter param, double x, double y);
CG_API void CGENTRY cgSetParameter3d(CGparameter param, double x, double y, double z);
CG_API void CGENTRY cgSetParameter4d(CGparameter param, double x, double y, double z, double w);
CG_API void CGENTRY cgSetParameter1i(CGparameter param, int x);
CG_API void CGENTRY cgSetParameter2i(CGparameter param, int x, int y);
CG_API void CGENTRY cgSetParameter3i(CGparameter param, int x, int y, int z);
CG_API void CGENTRY cgSetParameter4i(CGparameter param, int x, int y, int z, int w);
CG_API void CGENTRY cgSetParameter1fv(CGparameter param, const float *v);
CG_API void CGENTRY cgSetParameter2fv(CGparameter param, const float *v);
CG_API void CGENTRY cgSetParameter3fv(CGparameter param, const float *v);
CG_API void CGENTRY cgSetParameter4fv(CGparameter param, const float *v);
CG_API void CGENTRY cgSetParameter1dv(CGparameter param, const double *v);
CG_API void CGENTRY cgSetParameter2dv(CGparameter param, const double *v);
CG_API void CGENTRY cgSetParameter3dv(CGparameter param, const double *v);
CG_API void CGENTRY cgSetParameter4dv(CGparameter param, const double *v);
CG_API void CGENTRY cgSetParameter1iv(CGparameter param, const int *v);
CG_API void CGENTRY cgSetParameter2iv(CGparameter param, const int *v);
CG_API void CGENTRY cgSetParameter3iv(CGparameter param, const int *v);
CG_API void CGENTRY cgSetParameter4iv(CGparameter param, const int *v);
CG_API void CGENTRY cgSetMatrixParameterfr(CGparameter param, const float *matrix);
CG_API void CGENTRY cgSetMatrixParameterfc(CGparameter param, const float *matrix);
CG_API void CGENTRY cgSetMatrixParameterdr(CGparameter param, const double *matrix);
CG_API void CGENTRY cgSetMatrixParameterdc(CGparameter param, const double *matrix);
CG_API void CGENTRY cgSetMatrixParameterir(CGparameter param, const int *matrix);
CG_API void CGENTRY cgSetMatrixParameteric(CGparameter param, const int *matrix);
CG_API void CGENTRY cgGetMatrixParameterfr(CGparameter param, float *matrix);
CG_API void CGENTRY cgGetMatrixParameterfc(CGparameter param, float *matrix);
CG_API void CGENTRY cgGetMatrixParameterdr(CGparameter param, double *matrix);
CG_API void CGENTRY cgGetMatrixParameterdc(CGparameter param, double *matrix);
CG_API void CGENTRY cgGetMatrixParameterir(CGparameter param, int *matrix);
CG_API void CGENTRY cgGetMatrixParameteric(CGparameter param, int *matrix);
/* Any numeric parameter or array of them, all values at once. */
CG_API void CGENTRY cgSetParameterValuefr(CGparameter param, int nelements, const float *v);
CG_API void CGENTRY cgSetParameterValuefc(CGparameter param, int nelements, const float *v);
CG_API void CGENTRY cgSetParameterValuedr(CGparameter param, int nelements, const double *v);
CG_API void CGENTRY cgSetParameterValuedc(CGparameter param, int nelements, const double *v);
CG_API void CGENTRY cgSetParameterValueir(CGparameter param, int nelements, const int *v);
CG_API void CGENTRY cgSetParameterValueic(CGparameter param, int nelements, const int *v);
/* Returns the number of values written to v. */
CG_API int CGENTRY cgGetParameterValuefr(CGparameter param, int nelements, float *v);
CG_API int CGENTRY cgGetParameterValuefc(CGparameter param, int nelements, float *v);
CG_API int CGENTRY cgGetParameterValuedr(CGparameter param, int nelements, double *v);
CG_API int CGENTRY cgGetParameterValuedc(CGparameter param, int nelements, double *v);
CG_API int CGENTRY cgGetParameterValueir(CGparameter param, int nelements, int *v);
CG_API int CGENTRY cgGetParameterValueic(CGparameter param, int nelements, int *v);
CG_API int CGENTRY cgGetParameterDefaultValuefr(CGparameter param, int nelements, float *v);
CG_API int CGENTRY cgGetParameterDefaultValuefc(CGparameter param, int nelements, float *v);
CG_API int CGENTRY cgGetParameterDefaultValuedr(CGparameter param, int nelements, double *v);
CG_API int CGENTRY cgGetParameterDefaultValuedc(CGparameter param, int nelements, double *v);
CG_API int CGENTRY cgGetParameterDefaultValueir(CGparameter param, int nelements, int *v);
CG_API int CGENTRY cgGetParameterDefaultValueic(CGparameter param, int nelements, int *v);

/* Buffers (Cg 2.0; named uniform blocks, Cg 3.1): bytes a program reads as
 * its BUFFER[n], in the buffer layout (every scalar, vector and matrix row a
 * 16-byte register, as NV_parameter_buffer_object lays them out). */
typedef enum {
  CG_BUFFER_USAGE_STREAM_DRAW = 0, CG_BUFFER_USAGE_STREAM_READ = 1, CG_BUFFER_USAGE_STREAM_COPY = 2,
  CG_BUFFER_USAGE_STATIC_DRAW = 3, CG_BUFFER_USAGE_STATIC_READ = 4, CG_BUFFER_USAGE_STATIC_COPY = 5,
  CG_BUFFER_USAGE_DYNAMIC_DRAW = 6, CG_BUFFER_USAGE_DYNAMIC_READ = 7, CG_BUFFER_USAGE_DYNAMIC_COPY = 8
} CGbufferusage;
typedef enum {
  CG_MAP_READ = 0, CG_MAP_WRITE = 1, CG_MAP_READ_WRITE = 2, CG_MAP_WRITE_DISCARD = 3,
  CG_MAP_WRITE_NO_OVERWRITE = 4
} CGbufferaccess;

CG_API CGbuffer CGENTRY cgCreateBuffer(CGcontext context, int size, const void *data, CGbufferusage bufferUsage);
CG_API CGbool CGENTRY cgIsBuffer(CGbuffer buffer);
CG_API void CGENTRY cgSetBufferData(CGbuffer buffer, int size, const void *data);
CG_API void CGENTRY cgSetBufferSubData(CGbuffer buffer, int offset, int size, const void *data);
CG_API void *CGENTRY cgMapBuffer(CGbuffer buffer, CGbufferaccess access);
CG_API void CGENTRY cgUnmapBuffer(CGbuffer buffer);
CG_API void CGENTRY cgDestroyBuffer(CGbuffer buffer);
CG_API int CGENTRY cgGetBufferSize(CGbuffer buffer);
CG_API void CGENTRY cgSetProgramBuffer(CGprogram program, int bufferIndex, CGbuffer buffer);
CG_API CGbuffer CGENTRY cgGetProgramBuffer(CGprogram program, int bufferIndex);
CG_API int CGENTRY cgGetProgramBufferMaxSize(CGprofile profile);
CG_API int CGENTRY cgGetProgramBufferMaxIndex(CGprofile profile);
CG_API int CGENTRY cgGetParameterBufferIndex(CGparameter param);
CG_API int CGENTRY cgGetParameterBufferOffset(CGparameter param);
CG_API CGparameter CGENTRY cgGetNamedProgramUniformBuffer(CGprogram program, const char *blockName);
CG_API const char *CGENTRY cgGetUniformBufferBlockName(CGparameter param);
CG_API void CGENTRY cgSetUniformBufferParameter(CGparameter param, CGbuffer buffer);
CG_API CGbuffer CGENTRY cgGetUniformBufferParameter(CGparameter param);

#ifdef __cplusplus
}
#endif

#endif /* CGVK_CG_H */
