"""The programs cgvk's lit suites run besides cgvk's own (tests/cgc, tests/conformance).

CMake finds them (tests/lit/LitTools.cmake) and passes each as `--param NAME=PATH`;
run by hand, lit looks for them on PATH and in the llvm-14 folders Debian installs
them in. A tool found nowhere stops lit before any test runs, naming the tool and
its package, rather than failing tests one by one inside their RUN lines.
"""
import os
import re
import shutil
import sys

# name -> (where Debian puts it besides PATH, the package that installs it)
TOOLS = {
    'FileCheck': ('/usr/lib/llvm-14/bin', 'llvm-14-tools'),
    'not': ('/usr/lib/llvm-14/bin', 'llvm-14-tools'),
    'spirv-val': ('/usr/bin', 'spirv-tools'),
    'spirv-dis': ('/usr/bin', 'spirv-tools'),
    'glslangValidator': ('/usr/bin', 'glslang-tools'),
}

HERE = os.path.dirname(os.path.abspath(__file__))


def find(lit_config, name):
    """The tool's path: the parameter CMake passed, else PATH, else Debian's folder."""
    given = lit_config.params.get(name)
    if given:
        if not os.access(given, os.X_OK):
            lit_config.fatal('--param %s=%s is not an executable' % (name, given))
        return given
    hint, package = TOOLS[name]
    found = shutil.which(name) or shutil.which(name, path=hint)
    if not found:
        lit_config.fatal('%s not found (Debian package %s): install it or pass --param %s=PATH' % (name, package, name))
    return found


def word(name):
    """A pattern matching `name` as a command word of a RUN line, not inside a path or a longer name."""
    return r'(?<![^\s|;&(])' + re.escape(name) + r'(?=\s|$)'


def configure(config, lit_config):
    """Substitutes every tool's full path into RUN lines, and `%python` for this interpreter
    and `%exit N CMD` (CMD must exit with status N; lit's `not` knows only non-zero)."""
    paths = {name: find(lit_config, name) for name in TOOLS}
    config.substitutions += [(word(name), path) for name, path in paths.items()]
    config.substitutions += [
        ('%python', sys.executable),
        ('%exit', sys.executable + ' ' + os.path.join(HERE, 'exit_status.py')),
    ]
    # The Python runners (run_peer.py) call the tools by name: the found ones come first.
    folders = []
    for path in paths.values():
        if os.path.dirname(path) not in folders:
            folders.append(os.path.dirname(path))
    config.environment['PATH'] = os.pathsep.join(folders + [os.environ.get('PATH', '')])
    # The runners import each other; keep their bytecode out of the source tree.
    config.environment['PYTHONDONTWRITEBYTECODE'] = '1'
    return paths
