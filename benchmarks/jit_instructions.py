#!/usr/bin/env python3
"""Instructions llvmpipe's JIT code executes for cgvk's and glslang's module.

BM_GeneratedCode runs C6E3v's compute form with cgvk's SPIR-V (/0) and with
glslang's SPIR-V of the same source (/1) through one runtime. Their wall
times on a shared 2-core host move by a few percent from run to run; the
instructions the JIT code executes do not. This runs each under valgrind's
callgrind on lavapipe with LP_NUM_THREADS=0 (every workgroup on the calling
thread) and prints, for each module, the workgroups run and the instructions
per workgroup and per vertex: the inclusive cost of the anonymous code
(llvmpipe's JIT, object "???") entered from libvulkan_lvp.so, divided by the
number of those calls (one a workgroup). Google Benchmark makes a program
for each of its runs, so llvmpipe compiles each module more than once; the
copies can cost a little differently a workgroup (about 0.5%), so each copy
is a row of its own, in the order they were made, and copies compare with
the same copy of the other module.

Usage: benchmarks/jit_instructions.py [BENCH_BINARY]   (default build-perf/bin/cgvk_throughput_bench)
Needs valgrind. Both modules run 64 invocations a workgroup, a vertex each.
"""
import os
import re
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
binary = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build-perf/bin/cgvk_throughput_bench")
vertices = 65536
local_size = 64
env = dict(os.environ, CGVK_BENCH_SOURCE_DIR=root, CGVK_BENCH_VERTICES=str(vertices), LP_NUM_THREADS="0")
env.setdefault("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")

caller = re.compile(r"^\s*([\d,]+) \([ \d.]+%\)\s+<\s.*\(([\d,]+)x\) \[.*libvulkan_lvp\.so\]$")


def jit_cost(variant, out):
    subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", binary,
                    f"--benchmark_filter=BM_GeneratedCode/{variant}/", "--benchmark_min_time=0.01"],
                   env=env, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    tree = subprocess.run(["callgrind_annotate", "--tree=caller", "--inclusive=yes", out],
                          check=True, capture_output=True, text=True).stdout
    copies = []  # (address, instructions, calls) of each JIT entry lavapipe calls
    for block in tree.split("\n\n"):
        lines = block.splitlines()
        entry = [l for l in lines if "*  " in l and l.rstrip().endswith("[???]")]
        if not entry:
            continue
        instructions = calls = 0
        for l in lines:
            m = caller.match(l)
            if m:
                instructions += int(m.group(1).replace(",", ""))
                calls += int(m.group(2).replace(",", ""))
        if calls:
            copies.append((entry[0].split("???:")[1].split()[0], instructions, calls))
    if not copies:
        sys.exit(f"no JIT code entered from lavapipe in {out}")
    return sorted(copies)


with tempfile.TemporaryDirectory() as tmp:
    print(f"{'module':<10} {'copy':>5} {'workgroups':>11} {'Ir/workgroup':>13} {'Ir/vertex':>10}")
    for variant, name in ((0, "cgvk"), (1, "glslang")):
        for n, (_, ir, calls) in enumerate(jit_cost(variant, os.path.join(tmp, f"{name}.out"))):
            print(f"{name:<10} {n:>5} {calls:>11} {ir / calls:>13.1f} {ir / calls / local_size:>10.2f}")
