#!/usr/bin/env python3
"""Renders the Cg Toolkit's basic CgFX examples for docs/effects.md.

Each picture is the effect file as the Toolkit ships it, drawn by
`cgvk-run --effect` on the default device (lavapipe) with the vertices,
textures, matrices and clear colour its sample program gives: the simple
and texturing effects of Direct3D11/basic (a triangle), and the Cg
Tutorial's bump-mapped torus (OpenGL/advanced/cgfx_bumpdemo), its brick
normal map and normalization cube map read from the sample's headers.

  scripts/effect-pictures.py --cgvk-run build/bin/cgvk-run --out docs/images
"""
import argparse
import json
import math
import pathlib
import re
import struct
import subprocess
import sys
import tempfile
import zlib

TOOLKIT = pathlib.Path('/work/corpora/toolkit/examples')


def write_png(path, width, height, rgb):
    """An 8-bit RGBA PNG of `rgb` (width * height * 3 bytes, top row first)."""
    rows = b''
    for y in range(height):
        row = bytearray([0])
        for x in range(width):
            i = (y * width + x) * 3
            row += bytes(rgb[i:i + 3]) + b'\xff'
        rows += bytes(row)

    def chunk(kind, data):
        return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', zlib.crc32(kind + data) & 0xffffffff)

    png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, 8, 6, 0, 0, 0))
    png += chunk(b'IDAT', zlib.compress(rows)) + chunk(b'IEND', b'')
    pathlib.Path(path).write_bytes(png)


def header_bytes(path):
    """The numbers of an image header of the sample (`128,128,254, ...`), after its first comment."""
    text = pathlib.Path(path).read_text()
    text = re.sub(r'/\*.*?\*/', '', text, flags=re.S)
    return [int(n) for n in re.findall(r'\d+', text)]


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def perspective(fovy, aspect, near, far):  # gluPerspective
    f = 1 / math.tan(math.radians(fovy) / 2)
    return [[f / aspect, 0, 0, 0], [0, f, 0, 0], [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)],
            [0, 0, -1, 0]]


def look_at(eye, center, up):  # gluLookAt
    f = [c - e for c, e in zip(center, eye)]
    n = math.sqrt(sum(x * x for x in f))
    f = [x / n for x in f]
    s = [f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]]
    n = math.sqrt(sum(x * x for x in s))
    s = [x / n for x in s]
    u = [s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]]
    m = [[s[0], s[1], s[2], 0], [u[0], u[1], u[2], 0], [-f[0], -f[1], -f[2], 0], [0, 0, 0, 1]]
    t = [[1, 0, 0, -eye[0]], [0, 1, 0, -eye[1]], [0, 0, 1, -eye[2]], [0, 0, 0, 1]]
    return mul(m, t)


def run(cgvk_run, effect, technique, job, png, work, extra=()):
    job_path = pathlib.Path(work) / (pathlib.Path(png).stem + '.job.json')
    job_path.write_text(json.dumps(job))
    cmd = [cgvk_run, '--effect', str(effect), '--technique', technique, '--job', str(job_path), '--png', str(png),
           '--size', '128x128', *extra]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    print(png)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--cgvk-run', required=True)
    parser.add_argument('--out', required=True)
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    with tempfile.TemporaryDirectory() as work:
        basic = TOOLKIT / 'Direct3D11/basic'
        # cgfx_simple.cpp: three vertices, cleared to blue.
        run(args.cgvk_run, basic / 'cgfx_simple/cgfx_simple.cgfx', 'cgfx_simple',
            {'inputs': {'POSITION': [[-0.8, 0.8], [0.8, 0.8], [0.0, -0.8]]}, 'clear': [0, 0, 1, 1]},
            out / 'fx_simple.png', work)
        # cgfx_texture.cpp: the same triangle with texture coordinates, NVIDIA.png on Decal.
        run(args.cgvk_run, basic / 'cgfx_texture/cgfx_texture.cgfx', 'cgfx_texture',
            {'inputs': {'POSITION': [[-0.8, 0.8, 0], [0.8, 0.8, 0], [0.0, -0.8, 0]],
                        'TEXCOORD0': [[0, 0], [1, 0], [0.5, 1]]},
             'textures': {'Decal': str(basic / 'cgfx_texture/NVIDIA.png')}, 'clear': [0, 0, 1, 1]},
            out / 'fx_texture.png', work)
        # cgfx_bumpdemo.c: a 40 x 20 patch the vertex program rolls into a torus,
        # seen from (0, 0, 18) with gluPerspective(60, 1, 0.1, 100), its textures
        # from brick_image.h (level 0) and normcm_image.h (six 32 x 32 faces); its
        # clear colour, opaque (the window has no alpha).
        demo = TOOLKIT / 'OpenGL/advanced/cgfx_bumpdemo'
        brick = header_bytes(demo / 'brick_image.h')
        write_png(pathlib.Path(work) / 'brick.png', 128, 128, brick[:128 * 128 * 3])
        cube = header_bytes(demo / 'normcm_image.h')
        faces = []
        for face in range(6):
            name = f'normcm{face}.png'
            write_png(pathlib.Path(work) / name, 32, 32, cube[face * 32 * 32 * 3:(face + 1) * 32 * 32 * 3])
            faces.append(name)
        rows, columns = 20, 40
        points = [[i / columns, j / rows] for i in range(columns + 1) for j in range(rows + 1)]
        at = lambda i, j: i * (rows + 1) + j
        indices = []
        for i in range(columns):
            for j in range(rows):  # the quad strip's two triangles
                indices += [at(i, j), at(i + 1, j), at(i, j + 1), at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)]
        mvp = mul(perspective(60, 1, 0.1, 100), look_at([0, 0, 18], [0, 0, 0], [0, 1, 0]))
        run(args.cgvk_run, demo / 'bumpdemo.cgfx', 'bumpdemo_nv40',
            {'inputs': {'POSITION': points}, 'indices': indices,
             'uniforms': {'ModelViewProj': mvp, 'EyePosition': [0, 0, 18], 'LightPosition': [-8, 0, 15]},
             'textures': {'normalMap': 'brick.png', 'normalizeCube': faces}, 'clear': [0.1, 0.3, 0.6, 1]},
            out / 'fx_bumpdemo.png', work, ['--depth-test'])
    return 0


if __name__ == '__main__':
    sys.exit(main())
