# lit configuration for cgc's command-line tests (tests/cgc): every option and
# profile, from argument errors to the generated GLSL, HLSL and Metal.
#
#   ctest --test-dir build -R '^cgc_lit$'
#   python3 /usr/lib/llvm-14/build/utils/lit/lit.py -sv tests/cgc \
#     --param cgc=build/bin/cgc --param out=build/tests-cgc
#
# The other programs the RUN lines use (FileCheck, not, spirv-val, spirv-dis,
# glslangValidator) come from tests/lit/tool_paths.py: CMake passes the ones it
# found, lit run by hand looks for them itself.
import os
import sys

import lit.formats

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(here), 'lit'))
import tool_paths  # noqa: E402

config.name = 'cgc'
# bash, so RUN lines may use pipes, redirections and $(...).
config.test_format = lit.formats.ShTest(execute_external=True)
config.suffixes = ['.cg', '.test']
config.excludes = ['Inputs', 'Golden', 'lit.cfg.py']
config.test_source_root = here

cgc = lit_config.params.get('cgc', os.environ.get('CGVK_CGC', ''))
if not cgc or not os.path.exists(cgc):
    lit_config.fatal('pass --param cgc=PATH/TO/cgc (or set CGVK_CGC); got %r' % cgc)
config.test_exec_root = os.path.abspath(lit_config.params.get('out', os.path.join(os.path.dirname(cgc), '..', 'tests-cgc')))

config.substitutions += [
    ('%cgc', os.path.abspath(cgc)),
    ('%inputs', os.path.join(here, 'Inputs')),
]
tool_paths.configure(config, lit_config)
