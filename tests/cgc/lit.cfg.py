# lit configuration for cgc's command-line tests (tests/cgc).
#
#   python3 /usr/lib/llvm-14/build/utils/lit/lit.py -sv tests/cgc \
#     --param cgc=build/bin/cgc --param out=build/tests-cgc
#
# cmdline/ needs only the driver; compile/ needs the full compiler pipeline.
import os

import lit.formats

config.name = 'cgc'
# bash, so RUN lines may use pipes, redirections and $(...).
config.test_format = lit.formats.ShTest(execute_external=True)
config.suffixes = ['.cg', '.test']
config.excludes = ['Inputs', 'Golden', 'lit.cfg.py', 'exit_status.py']
config.test_source_root = os.path.dirname(__file__)

cgc = lit_config.params.get('cgc', os.environ.get('CGVK_CGC', ''))
if not cgc or not os.path.exists(cgc):
    lit_config.fatal('pass --param cgc=PATH/TO/cgc (or set CGVK_CGC); got %r' % cgc)
config.test_exec_root = os.path.abspath(lit_config.params.get('out', os.path.join(os.path.dirname(cgc), '..', 'tests-cgc')))

llvm_bin = '/usr/lib/llvm-14/bin'
here = config.test_source_root
config.substitutions += [
    ('%cgc', os.path.abspath(cgc)),
    # %exit N CMD...: succeeds only when CMD exits with status N (lit's `not` only knows "non-zero").
    ('%exit', 'python3 ' + os.path.join(here, 'exit_status.py')),
    ('%inputs', os.path.join(here, 'Inputs')),
    ('FileCheck', os.path.join(llvm_bin, 'FileCheck')),
]
config.environment['PATH'] = llvm_bin + os.pathsep + os.environ.get('PATH', '')
