#!/usr/bin/env python3
"""The layering check of docs/ARCHITECTURE.md: fails when a library includes a header of a
library it may not include, when its CMake target links one, or when a third-party header is
included outside the libraries that own it, or when a library that does no file I/O includes a
header that reads or writes files.

The allowed graph is read from the document itself (the tables between the
<!-- layers:begin --> / <!-- layers:end --> and <!-- exclusive:begin --> / <!-- exclusive:end -->
markers, and the optional <!-- no_file_io --> and <!-- file_io --> tables: the libraries that do
no file I/O and the headers that do it), so the document and the check cannot drift; the drawing by levels between
<!-- levels:begin --> / <!-- levels:end --> must agree with the table. A library may include
itself, the libraries its row names, and, transitively, everything those may include.

  check_layers.py --root SRC --doc SRC/docs/ARCHITECTURE.md [--targets BUILD/architecture/targets.txt]

--targets is written by tests/architecture/CMakeLists.txt at configure time: one line per
omni3d library or executable, `target: dep;dep;...` (its LINK_LIBRARIES). Without it only the
includes are checked. Exit 0 when everything agrees, 1 with one line per violation.
"""
import argparse
import pathlib
import re
import sys

SOURCE_SUFFIXES = {".h", ".hpp", ".cpp", ".cc", ".inc"}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')


def table_rows(text, marker, doc, optional=False):
    """The cells of each body row of the Markdown table between the marker comments."""
    match = re.search(rf"<!-- {marker}:begin -->(.*?)<!-- {marker}:end -->", text, re.S)
    if not match:
        if optional:
            return []
        sys.exit(f"{doc}: no <!-- {marker}:begin --> ... <!-- {marker}:end --> table")
    rows = []
    for line in match.group(1).splitlines():
        line = line.strip()
        if not line.startswith("|") or re.fullmatch(r"\|[\s|:-]+\|", line):
            continue
        rows.append([cell.strip().strip("`") for cell in line.strip("|").split("|")])
    return rows[1:]  # the first row is the header


def names(cell):
    return [] if cell in ("", "-", "—") else [n.strip().strip("`") for n in cell.split(",")]


def read_graph(doc):
    text = doc.read_text()
    layers = {}
    for row in table_rows(text, "layers", doc):
        name, folder, target, may_include = row[:4]
        layers[name] = {"folder": folder, "target": target, "deps": names(may_include)}
    exclusive = [(row[0], names(row[1])) for row in table_rows(text, "exclusive", doc)]
    no_file_io = [row[0] for row in table_rows(text, "no_file_io", doc, optional=True)]
    file_io = [row[0] for row in table_rows(text, "file_io", doc, optional=True)]
    return layers, exclusive, (no_file_io, file_io)


def closure(layers, problems):
    """name -> every library it may include; reports unknown names and cycles."""
    allowed = {}

    def visit(name, path):
        if name in allowed:
            return allowed[name]
        if name in path:
            problems.append("the graph has a cycle: " + " -> ".join(path + [name]))
            return set()
        result = set()
        for dep in layers[name]["deps"]:
            if dep not in layers:
                problems.append(f"{name} may include '{dep}', which is not a row of the table")
                continue
            result |= {dep} | visit(dep, path + [name])
        allowed[name] = result
        return result

    for name in layers:
        visit(name, [])
    return allowed


def check_levels(text, layers, problems):
    """The drawing by levels, if the document has one, against the levels the table gives."""
    match = re.search(r"<!-- levels:begin -->(.*?)<!-- levels:end -->", text, re.S)
    if not match:
        return
    level = {}

    def depth(name):
        if name not in level:
            level[name] = 0  # a cycle is reported by closure()
            level[name] = 1 + max((depth(d) for d in layers[name]["deps"] if d in layers),
                                  default=-1)
        return level[name]

    drawn = {}
    for line in match.group(1).splitlines():
        cells = line.split()
        if cells and cells[0].isdigit():
            drawn.update({name: int(cells[0]) for name in cells[1:]})
    for name in layers:
        if drawn.get(name) != depth(name):
            problems.append(f"the levels drawing puts {name} on line {drawn.get(name)}, "
                            f"the table on level {depth(name)}")
    for name in sorted(set(drawn) - set(layers)):
        problems.append(f"the levels drawing names {name}, which is not a row of the table")


def sources(root, folder):
    base = root / folder
    return sorted(p for p in base.rglob("*") if p.suffix in SOURCE_SUFFIXES and p.is_file())


def includes(path):
    for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
        match = INCLUDE.match(line)
        if match:
            yield number, match.group(1)


def check_folders(root, layers, problems):
    for name, layer in layers.items():
        base = root / layer["folder"]
        if not base.is_dir():
            problems.append(f"{name}: folder {layer['folder']} does not exist")
        headers = base / "include" / "omni3d"
        if headers.is_dir() and not (headers / name).is_dir():
            problems.append(f"{name}: its public headers must be in "
                            f"{layer['folder']}/include/omni3d/{name}/")


def check_includes(root, layers, allowed, exclusive, problems):
    """Every omni3d/<lib>/ include against the graph; every exclusive prefix against its owners."""
    used = {name: set() for name in layers}
    for name, layer in layers.items():
        for path in sources(root, layer["folder"]):
            where = path.relative_to(root)
            for number, header in includes(path):
                lib = re.match(r"omni3d/([A-Za-z0-9_]+)/", header)
                if lib and lib.group(1) != name:
                    used[name].add(lib.group(1))
                    if lib.group(1) not in allowed[name]:
                        problems.append(f"{where}:{number}: {name} includes <{header}>, but "
                                        f"{name} may include only: "
                                        f"{', '.join(sorted(allowed[name])) or 'nothing'}")
                for prefix, owners in exclusive:
                    if header.startswith(prefix) and name not in owners:
                        problems.append(f"{where}:{number}: {name} includes <{header}>; only "
                                        f"{', '.join(owners)} may include {prefix}")
    return used


def check_file_io(root, layers, file_io, problems):
    """The libraries that do no file I/O against the headers that read or write files."""
    no_file_io, headers = file_io
    for name in no_file_io:
        if name not in layers:
            problems.append(f"the no-file-I/O table names {name}, which is not a row of the table")
            continue
        for path in sources(root, layers[name]["folder"]):
            for number, header in includes(path):
                for prefix in headers:
                    if header.startswith(prefix):
                        problems.append(f"{path.relative_to(root)}:{number}: {name} includes "
                                        f"<{header}>, which reads or writes files; {name} does no "
                                        "file I/O (the pipelines layer does it)")


def check_targets(targets_file, layers, allowed, used, problems):
    """The CMake link dependencies: within the graph, and naming every library included."""
    links = {}
    for line in pathlib.Path(targets_file).read_text().splitlines():
        target, _, deps = line.partition(":")
        links[target.strip()] = [d for d in deps.strip().split(";") if d]
    by_target = {layer["target"]: name for name, layer in layers.items()}
    for target in links:
        if target not in by_target:
            problems.append(f"CMake target {target} is not a row of the layers table "
                            "(add it to docs/ARCHITECTURE.md)")
    for name, layer in layers.items():
        if layer["target"] not in links:
            problems.append(f"{name}: CMake target {layer['target']} does not exist")
            continue
        linked = {by_target[d] for d in links[layer["target"]] if d in by_target}
        for dep in sorted(linked - allowed[name]):
            problems.append(f"{layer['folder']}/CMakeLists.txt: {layer['target']} links "
                            f"{layers[dep]['target']}, but {name} may not include {dep}")
        for dep in sorted((used[name] & allowed[name]) - linked):
            problems.append(f"{layer['folder']}/CMakeLists.txt: {name} includes {dep}'s "
                            f"headers but {layer['target']} does not link "
                            f"{layers[dep]['target']} directly")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", required=True, type=pathlib.Path)
    parser.add_argument("--doc", required=True, type=pathlib.Path)
    parser.add_argument("--targets")
    args = parser.parse_args()
    layers, exclusive, file_io = read_graph(args.doc)
    problems = []
    allowed = closure(layers, problems)
    check_levels(args.doc.read_text(), layers, problems)
    check_folders(args.root, layers, problems)
    used = check_includes(args.root, layers, allowed, exclusive, problems)
    check_file_io(args.root, layers, file_io, problems)
    if args.targets:
        check_targets(args.targets, layers, allowed, used, problems)
    for problem in problems:
        print(problem)
    print(f"check_layers: {len(layers)} layers, {len(problems)} violation(s) of {args.doc}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
