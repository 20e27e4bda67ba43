#!/usr/bin/env python3
"""Fails when a layer of fdmkit includes a higher one (docs/architecture.md, "The layers").

Each layer is a directory pair, include/fdmkit/LAYER and src/LAYER, and one CMake library. The
order comes from `set(FDMKIT_LAYERS ...)` in CMakeLists.txt (or --layers); a layer may include
its own headers and those of the layers before it, nothing after it. Static libraries do not
fail on an upward include, so the build runs this script before it compiles any layer, and ctest
runs it again. It checks, in every file under include/fdmkit/LAYER and src/LAYER:
  - `#include "fdmkit/OTHER/..."`: OTHER must come before LAYER. A forwarding header (left
    where a header used to be: "// Forwarding header: ..." and nothing but includes) counts as
    the layers it forwards to, so an old path keeps working while what it reaches is allowed;
  - `#include "../..."`: no reaching into another layer's directory by a relative path;
  - `#include <toml++/...>` and `<pugixml.hpp>`: file formats are read in io (and above) only;
  - a directory of src/ or include/fdmkit/ that is not a layer: a new one must be given its
    place in FDMKIT_LAYERS.
Exit status 0 when clean, 1 with one line per violation (file:line: what and why), 2 on usage
errors. Standard library only, so it runs with any python3.
"""
import argparse
import os
import re
import sys

INCLUDE_RE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
# Third-party headers only the file-format layers may include: (prefix, lowest layer allowed).
FORMAT_HEADERS = (("toml++/", "io"), ("pugixml", "io"))


def usage_error(message):
    print(f"check_layers: {message}", file=sys.stderr)
    sys.exit(2)


def layers_from_cmake(root):
    """The FDMKIT_LAYERS list of ROOT/CMakeLists.txt."""
    path = os.path.join(root, "CMakeLists.txt")
    try:
        text = open(path, encoding="utf-8").read()
    except OSError as e:
        usage_error(f"{path}: {e.strerror}; pass --layers")
    m = re.search(r"set\(\s*FDMKIT_LAYERS\s+([^)]*)\)", text)
    if not m:
        usage_error(f"{path}: no set(FDMKIT_LAYERS ...); pass --layers")
    return m.group(1).split()


def layer_files(root, layer):
    for top in (os.path.join(root, "include", "fdmkit", layer), os.path.join(root, "src", layer)):
        for dirpath, _, names in os.walk(top):
            for n in sorted(names):
                if n.endswith((".hpp", ".h", ".cpp", ".cc", ".ipp")):
                    yield os.path.join(dirpath, n)


def includes(path):
    """(line number, delimiter, target) of every #include of a file."""
    out = []
    with open(path, encoding="utf-8", errors="replace") as f:
        for i, line in enumerate(f, 1):
            m = INCLUDE_RE.match(line)
            if m:
                out.append((i, m.group(1), m.group(2)))
    return out


def is_forwarder(path):
    """A header marked "// Forwarding header" that is nothing but #pragma once, comments and
    includes of fdmkit headers."""
    if not path.endswith((".hpp", ".h")) or not os.path.isfile(path):
        return False
    found = marked = False
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            s = line.strip()
            if s.startswith("// Forwarding header"):
                marked = True
            if not s or s.startswith("//") or s == "#pragma once":
                continue
            m = INCLUDE_RE.match(s)
            if m and m.group(1) == '"' and m.group(2).startswith("fdmkit/"):
                found = True
                continue
            return False
    return found and marked


class Checker:
    def __init__(self, root, layers):
        self.root = root
        self.layers = layers
        self.rank = {name: i for i, name in enumerate(layers)}
        self.memo = {}

    def header_path(self, target):
        return os.path.join(self.root, "include", target)

    def effective_layers(self, target, seen=()):
        """The layers an `#include "fdmkit/L/..."` really brings in: L, or for a forwarding
        header the layers of what it forwards to. None for a layer that is not in the list."""
        if target in self.memo:
            return self.memo[target]
        parts = target.split("/")
        layer = parts[1] if len(parts) > 2 else None
        if layer not in self.rank:
            return None
        path = self.header_path(target)
        result = {layer}
        if target not in seen and is_forwarder(path):
            result = set()
            for _, _, t in includes(path):
                sub = self.effective_layers(t, seen + (target,))
                if sub is None:
                    return None
                result |= sub
        self.memo[target] = result
        return result

    def check(self):
        problems = []
        order = " < ".join(self.layers)
        for top in (os.path.join(self.root, "src"), os.path.join(self.root, "include", "fdmkit")):
            if not os.path.isdir(top):
                continue
            for d in sorted(os.listdir(top)):
                if os.path.isdir(os.path.join(top, d)) and d not in self.rank:
                    problems.append(f"{os.path.join(top, d)}: directory '{d}' is no layer; give it its place "
                                    f"in FDMKIT_LAYERS (CMakeLists.txt: {order})")
        for layer in self.layers:
            here = self.rank[layer]
            for path in layer_files(self.root, layer):
                rel = os.path.relpath(path, self.root)
                for line, delim, target in includes(path):
                    where = f"{rel}:{line}"
                    if delim == "<":
                        for prefix, lowest in FORMAT_HEADERS:
                            if target.startswith(prefix) and lowest in self.rank and here < self.rank[lowest]:
                                problems.append(f"{where}: layer '{layer}' includes <{target}>: file formats are "
                                                f"read in '{lowest}' and above only")
                        continue
                    if target.startswith("fdmkit/"):
                        eff = self.effective_layers(target)
                        if eff is None:
                            problems.append(f"{where}: includes \"{target}\", which is in no layer (expected "
                                            f"fdmkit/LAYER/..., LAYER one of {order})")
                            continue
                        higher = sorted((l for l in eff if self.rank[l] > here), key=self.rank.get)
                        if higher:
                            via = "" if eff == {target.split('/')[1]} else " (a forwarding header to it)"
                            problems.append(f"{where}: layer '{layer}' includes \"{target}\"{via} of the higher "
                                            f"layer '{higher[-1]}'; a layer may include only those before it: {order}")
                    elif ".." in target.split("/"):
                        resolved = os.path.normpath(os.path.join(os.path.dirname(path), target))
                        mine = [os.path.join(self.root, "src", layer), os.path.join(self.root, "include", "fdmkit", layer)]
                        if not any(resolved.startswith(m + os.sep) for m in mine):
                            problems.append(f"{where}: layer '{layer}' includes \"{target}\" outside its own "
                                            f"directories; include another layer's header as \"fdmkit/LAYER/...\"")
        return problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."),
                    help="the source tree (default: this script's repository)")
    ap.add_argument("--layers", help="comma-separated, lowest first (default: FDMKIT_LAYERS of ROOT/CMakeLists.txt)")
    ap.add_argument("--stamp", help="file to touch when the check passes (the build's step)")
    a = ap.parse_args(argv)
    root = os.path.abspath(a.root)
    layers = a.layers.split(",") if a.layers else layers_from_cmake(root)
    problems = Checker(root, layers).check()
    for p in problems:
        print(p)
    if problems:
        print(f"check_layers: {len(problems)} include(s) against the layer order; see docs/architecture.md",
              file=sys.stderr)
        return 1
    if a.stamp:
        with open(a.stamp, "w") as f:
            f.write("ok\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
