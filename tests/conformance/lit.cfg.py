# lit configuration of the conformance suite (tests/conformance, docs/testing.md).
#
#   python3 /usr/lib/llvm-14/build/utils/lit/lit.py -sv tests/conformance \
#     --param bin=build/bin --param out=build/conformance
#
# FileCheck, not, spirv-val, spirv-dis and glslangValidator come from
# tests/lit/tool_paths.py (the paths CMake found, or a search of its own).
#
# Tests listed in known-failures.txt run as XFAIL: a failure is expected and
# reported as such, an unexpected pass (XPASS) fails the suite so the entry
# gets removed once the compiler is fixed.
import os

import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, 'tools'))
sys.path.insert(0, os.path.join(os.path.dirname(here), 'lit'))
import tool_paths  # noqa: E402
from conformance_format import ConformanceTest, read_known_failures  # noqa: E402


known = read_known_failures(os.path.join(here, 'known-failures.txt'))
config.name = 'conformance'
config.test_format = ConformanceTest(known)
config.suffixes = ['.cg', '.cgfx']
config.excludes = ['Inputs', 'tools']
config.test_source_root = here

bindir = os.path.abspath(lit_config.params.get('bin', os.environ.get('CGVK_BIN', '')))
cgc = os.path.join(bindir, 'cgc')
cgvk_run = os.path.join(bindir, 'cgvk-run')
for tool in (cgc, cgvk_run):
    if not os.path.exists(tool):
        lit_config.fatal('pass --param bin=DIR holding cgc and cgvk-run (or set CGVK_BIN); no %r' % tool)
out = os.path.abspath(lit_config.params.get('out', os.path.join(bindir, '..', 'conformance')))
config.test_exec_root = os.path.join(out, 'lit')

# cgvk-run --spirv runs a module cgvk did not compile (the peer tests' --run half).
import subprocess  # noqa: E402
try:
    run_help = subprocess.run([cgvk_run, '--help'], capture_output=True, text=True, timeout=30).stdout
except (OSError, subprocess.SubprocessError):
    run_help = ''
if '--spirv' in run_help:
    config.available_features.add('cgvk-run-spirv')

py = sys.executable + ' '
config.substitutions += [
    ('%exec', py + os.path.join(here, 'run_exec.py') + ' --cgvk-run ' + cgvk_run),
    ('%render', py + os.path.join(here, 'run_render.py') + ' --cgvk-run ' + cgvk_run),
    ('%diag', py + os.path.join(here, 'run_diag.py') + ' --cgc ' + cgc),
    ('%roundtrip', py + os.path.join(here, 'run_peer.py') + ' roundtrip --cgc ' + cgc + ' --cgvk-run ' + cgvk_run),
    ('%differential', py + os.path.join(here, 'run_peer.py') + ' differential --cgc ' + cgc + ' --cgvk-run ' + cgvk_run),
    ('%cgvk-run', cgvk_run),
    ('%cgc', cgc),
    ('%inputs', os.path.join(here, 'Inputs')),
]
tool_paths.configure(config, lit_config)
config.environment['VK_DRIVER_FILES'] = os.environ.get('VK_DRIVER_FILES', '/usr/share/vulkan/icd.d/lvp_icd.x86_64.json')
config.environment['LP_NUM_THREADS'] = '1'
config.environment['CGVK_CONF_RECORDS'] = os.path.join(out, 'precision')
# The device and the validation layer where the caller found them (a GPU
# machine's carried layer is on VK_LAYER_PATH, not in the system's folders).
for name in ('CGVK_DEVICE', 'VK_LAYER_PATH', 'VK_ADD_LAYER_PATH'):
    if name in os.environ:
        config.environment[name] = os.environ[name]

# The device the tests run on, asked of cgvk-run once: %device is its name,
# and tests about lavapipe say `REQUIRES: lavapipe` (docs/testing.md, "On a GPU").
import json  # noqa: E402
device_name = ''
try:
    os.makedirs(out, exist_ok=True)
    probe = os.path.join(out, 'device_probe')
    with open(probe + '.cg', 'w') as f:
        f.write('float4 main(float4 p : POSITION) : POSITION { return p; }\n')
    with open(probe + '.json', 'w') as f:
        f.write('{"inputs": {"POSITION": [[0, 0, 0, 1]]}}\n')
    env = dict(os.environ, **{k: config.environment[k] for k in ('VK_DRIVER_FILES', 'LP_NUM_THREADS')})
    if 'CGVK_DEVICE' in config.environment:
        env['CGVK_DEVICE'] = config.environment['CGVK_DEVICE']
    answer = subprocess.run([cgvk_run, probe + '.cg', '--job', probe + '.json'], capture_output=True, text=True,
                            timeout=60, env=env)
    device_name = json.loads(answer.stdout)['device']
except (OSError, subprocess.SubprocessError, ValueError, KeyError):
    pass
if 'llvmpipe' in device_name:
    config.available_features.add('lavapipe')
config.substitutions.append(('%device', device_name))
