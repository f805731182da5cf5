"""Checks cgc -reflect's JSON for C6E4v_litKeyFrame against the facts of
cg-facts.md (attribute locations, std140 offsets of the Light struct)."""
import json
import sys

r = json.load(open(sys.argv[1]))
fail = []


def expect(what, got, want):
    if got != want:
        fail.append('%s: got %r, want %r' % (what, got, want))


expect('entry', r['entry'], 'C6E4v_litKeyFrame')
expect('stage', r['stage'], 'vertex')
inputs = {i['name']: i for i in r['inputs']}
for name, sem, loc, ty in [('positionA', 'POSITION', 0, 'float3'), ('normalA', 'NORMAL', 2, 'float3'),
                           ('positionB', 'TEXCOORD1', 9, 'float3'), ('normalB', 'TEXCOORD2', 10, 'float3'),
                           ('texCoord', 'TEXCOORD0', 8, 'float2')]:
    i = inputs.get(name, {})
    expect(name + '.semantic', i.get('semantic'), sem)
    expect(name + '.location', i.get('location'), loc)
    expect(name + '.type', i.get('type'), ty)
outputs = {o['semantic']: o for o in r['outputs']}
expect('POSITION output builtin', outputs.get('POSITION', {}).get('builtin'), 'Position')
expect('POSITION output location', outputs.get('POSITION', {}).get('location'), None)
uniforms = {u['path']: u for u in r['uniforms']}
# std140 (GL 4.5 spec 7.6.2.2): keyFrameBlend at 0; the Light struct aligns
# to 16: eyePosition 16, lightPosition 32, lightColor 48, specularExponent 64,
# ambient 68; its members end at 72 of its 16..80 (size rounded up to 64), so
# the float4x4 follows at 80 and the block is 144 bytes.
for path, ty, off in [('keyFrameBlend', 'float', 0), ('light.eyePosition', 'float3', 16),
                      ('light.lightPosition', 'float3', 32), ('light.lightColor', 'float4', 48),
                      ('light.specularExponent', 'float', 64), ('light.ambient', 'float', 68),
                      ('modelViewProj', 'float4x4', 80)]:
    u = uniforms.get(path, {})
    expect(path + '.type', u.get('type'), ty)
    expect(path + '.offset', u.get('offset'), off)
    expect(path + '.set', u.get('set'), 0)
m = uniforms.get('modelViewProj', {})
expect('modelViewProj.size', m.get('size'), 64)
expect('modelViewProj.matrixStride', m.get('matrixStride'), 16)
expect('modelViewProj.rowMajor', m.get('rowMajor'), True)
expect('uniformBlock.size', (r.get('uniformBlock') or {}).get('size'), 144)
expect('samplers', r['samplers'], [])
if fail:
    sys.exit('\n'.join(fail))
