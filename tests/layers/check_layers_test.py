#!/usr/bin/env python3
"""scripts/check_layers.py on small fixture trees: it must refuse what breaks the layer order
(an upward include, a forwarding header that leads upward, a relative path into another layer,
a file-format header below io, a directory that is no layer) and accept a tree that keeps it.
Run by ctest (Layers.CheckerRefusesUpwardIncludes); standard library only."""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKER = os.path.join(HERE, "..", "..", "scripts", "check_layers.py")
LAYERS = "base,math,env,model"


def tree(files):
    """A temporary source tree holding `files` ({relative path: text})."""
    d = tempfile.TemporaryDirectory()
    for rel, text in files.items():
        p = os.path.join(d.name, rel)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        with open(p, "w") as f:
            f.write(text)
    return d


def check(files, layers=LAYERS):
    with tree(files) as root:
        r = subprocess.run([sys.executable, CHECKER, "--root", root, "--layers", layers],
                           capture_output=True, text=True)
        return r.returncode, r.stdout


# A clean tree: each layer includes itself and those before it.
CLEAN = {
    "include/fdmkit/base/error.hpp": "#pragma once\nstruct Error {};\n",
    "include/fdmkit/math/vec.hpp": '#pragma once\n#include "fdmkit/base/error.hpp"\n#include <cmath>\n',
    "src/math/vec.cpp": '#include "fdmkit/math/vec.hpp"\n',
    "include/fdmkit/env/air.hpp": '#pragma once\n#include "fdmkit/math/vec.hpp"\n',
    "src/env/air.cpp": '#include "fdmkit/env/air.hpp"\n#include "local.hpp"\n',
    "src/env/local.hpp": "#pragma once\n",
    "include/fdmkit/model/plane.hpp": '#pragma once\n#include "fdmkit/env/air.hpp"\n',
    "src/model/plane.cpp": '#include "fdmkit/model/plane.hpp"\n#include "fdmkit/base/error.hpp"\n',
}


class CheckLayers(unittest.TestCase):
    def test_a_tree_that_keeps_the_order_passes(self):
        code, out = check(CLEAN)
        self.assertEqual(code, 0, out)
        self.assertEqual(out, "")

    def test_an_upward_include_in_a_source_fails_naming_file_and_line(self):
        files = dict(CLEAN)
        files["src/env/air.cpp"] = '#include "fdmkit/env/air.hpp"\n\n#include "fdmkit/model/plane.hpp"\n'
        code, out = check(files)
        self.assertEqual(code, 1, out)
        self.assertIn("src/env/air.cpp:3: layer 'env' includes \"fdmkit/model/plane.hpp\"", out)
        self.assertIn("higher layer 'model'", out)
        self.assertEqual(len(out.splitlines()), 1, out)

    def test_an_upward_include_in_a_header_fails(self):
        files = dict(CLEAN)
        files["include/fdmkit/math/vec.hpp"] = '#pragma once\n#include "fdmkit/env/air.hpp"\n'
        code, out = check(files)
        self.assertEqual(code, 1, out)
        self.assertIn("include/fdmkit/math/vec.hpp:2: layer 'math'", out)

    def test_a_cycle_between_two_layers_fails(self):
        # math -> env is upward; env -> math is allowed: the cycle is reported at its upward edge.
        files = dict(CLEAN)
        files["src/math/vec.cpp"] = '#include "fdmkit/math/vec.hpp"\n#include "fdmkit/env/air.hpp"\n'
        code, out = check(files)
        self.assertEqual(code, 1, out)
        self.assertIn("src/math/vec.cpp:2:", out)

    def test_a_forwarding_header_counts_as_what_it_forwards_to(self):
        files = dict(CLEAN)
        # An old path in a higher layer that forwards down: including it from below is fine.
        files["include/fdmkit/model/error.hpp"] = '#pragma once\n// Forwarding header: moved.\n#include "fdmkit/base/error.hpp"\n'
        files["src/env/air.cpp"] = '#include "fdmkit/model/error.hpp"\n'
        code, out = check(files)
        self.assertEqual(code, 0, out)
        # ... but a forwarder that leads upward is refused where it is used and where it stands.
        files["include/fdmkit/env/plane_fwd.hpp"] = '#pragma once\n// Forwarding header\n#include "fdmkit/model/plane.hpp"\n'
        files["src/math/vec.cpp"] = '#include "fdmkit/env/plane_fwd.hpp"\n'
        code, out = check(files)
        self.assertEqual(code, 1, out)
        self.assertIn("src/math/vec.cpp:1: layer 'math' includes \"fdmkit/env/plane_fwd.hpp\" (a forwarding header", out)
        self.assertIn("include/fdmkit/env/plane_fwd.hpp:3: layer 'env'", out)

    def test_a_relative_include_into_another_layer_fails(self):
        files = dict(CLEAN)
        files["src/env/air.cpp"] = '#include "../model/plane_private.hpp"\n'
        files["src/model/plane_private.hpp"] = "#pragma once\n"
        code, out = check(files)
        self.assertEqual(code, 1, out)
        self.assertIn("outside its own directories", out)

    def test_file_formats_are_read_in_io_only(self):
        files = dict(CLEAN)
        files["src/env/air.cpp"] = "#include <toml++/toml.h>\n"
        code, out = check(files, LAYERS + ",io")
        self.assertEqual(code, 1, out)
        self.assertIn("layer 'env' includes <toml++/toml.h>", out)
        files["src/env/air.cpp"] = '#include "fdmkit/env/air.hpp"\n'
        files["src/io/reader.cpp"] = "#include <toml++/toml.h>\n#include <pugixml.hpp>\n"
        code, out = check(files, LAYERS + ",io")
        self.assertEqual(code, 0, out)

    def test_a_directory_that_is_no_layer_fails(self):
        files = dict(CLEAN)
        files["src/extra/x.cpp"] = '#include "fdmkit/math/vec.hpp"\n'
        code, out = check(files)
        self.assertEqual(code, 1, out)
        self.assertIn("directory 'extra' is no layer", out)

    def test_an_include_of_no_layer_fails(self):
        files = dict(CLEAN)
        files["src/env/air.cpp"] = '#include "fdmkit/nowhere/x.hpp"\n'
        code, out = check(files)
        self.assertEqual(code, 1, out)
        self.assertIn("which is in no layer", out)

    def test_the_order_is_read_from_cmake_when_not_given(self):
        files = dict(CLEAN)
        files["CMakeLists.txt"] = "set(FDMKIT_LAYERS base math\n    env model)\n"
        files["src/env/air.cpp"] = '#include "fdmkit/model/plane.hpp"\n'
        with tree(files) as root:
            r = subprocess.run([sys.executable, CHECKER, "--root", root], capture_output=True, text=True)
        self.assertEqual(r.returncode, 1, r.stdout)
        self.assertIn("base < math < env < model", r.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
