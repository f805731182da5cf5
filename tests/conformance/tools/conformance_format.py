"""The lit test format of the conformance suite: lit's ShTest, with the tests
named in known-failures.txt run as XFAIL. It lives in a module of its own
because lit pickles the format to send tests to its worker processes."""
import lit.formats
import lit.TestRunner


def read_known_failures(path):
    """known-failures.txt: `area/test.cg  reason` per line, # comments."""
    known = {}
    with open(path, encoding='utf-8') as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith('#'):
                continue
            name, _, reason = line.partition(' ')
            known[name] = reason.strip()
    return known


class ConformanceTest(lit.formats.ShTest):
    def __init__(self, known):
        super().__init__(execute_external=True)
        self.known = known

    def execute(self, test, litConfig):
        rel = '/'.join(test.path_in_suite)
        if rel in self.known:
            # executeShTest adds the file's own XFAIL: lines to this list.
            test.xfails = ['*']
        return lit.TestRunner.executeShTest(test, litConfig, self.execute_external)
