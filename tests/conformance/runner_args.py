"""The command line the conformance runners share: `--TOOL PATH TEST.cg [options...]`."""
import os
import sys


def tool_and_test(argv, option, env, usage):
    """(tool, test, options) from `option PATH TEST.cg options...`, the tool's path from the
    environment variable `env` where the option is not given; None after printing `usage`."""
    tool = os.environ.get(env, '')
    if len(argv) >= 2 and argv[0] == option:
        tool, argv = argv[1], argv[2:]
    if not argv or not tool:
        sys.stderr.write('usage: %s\n' % usage)
        return None
    return tool, argv[0], argv[1:]
