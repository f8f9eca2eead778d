#!/usr/bin/env python3
"""The shape of the code that issue 29 sets targets for, measured on the tree as it stands.

  python3 bench/code_shape.py [--top N]

Prints, for the library code (each library's folder but its tests/: include/, src/, hw/backends/; tests, fuzz targets and the
programs in nodes/ left out):
  - each library's non-blank lines and its share of all library lines,
  - the number of public headers of each library (include/),
  - the longest functions and the longest classes or structs (lines from the first line of the
    definition to its closing brace; lambdas and local classes count towards the function they
    are written in, a class's inline member functions are measured on their own too).
"""
import argparse
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SOURCE_SUFFIXES = {".cpp", ".hpp", ".inc", ".h"}


def library_folders():
    """Every folder holding a library: one with a CMakeLists.txt and an src/ folder."""
    folders = []
    for cmake in sorted(ROOT.glob("**/CMakeLists.txt")):
        folder = cmake.parent
        relative = folder.relative_to(ROOT)
        if relative.parts and relative.parts[0] in ("build", "tests", "bench", "nodes"):
            continue
        if (folder / "src").is_dir():
            folders.append(folder)
    return folders


def library_files(folder):
    """The library's sources: include/, src/ and its other folders (hw/backends/), not tests/."""
    for path in sorted(folder.glob("**/*")):
        if "tests" in path.relative_to(folder).parts:
            continue
        if path.suffix in SOURCE_SUFFIXES and path.is_file():
            yield path


def non_blank_lines(path):
    return sum(1 for line in path.read_text(encoding="utf-8").splitlines() if line.strip())


def strip_code(text):
    """The text with comments, string and character literals and preprocessor lines blanked
    (newlines kept, so line numbers stay)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#" :
            while i < n and (text[i] != "\n" or text[i - 1] == "\\"):
                out.append("\n" if text[i] == "\n" else " ")
                i += 1
            continue
        if c == "/" and text.startswith("//", i):
            while i < n and text[i] != "\n":
                i += 1
            continue
        if c == "/" and text.startswith("/*", i):
            end = text.index("*/", i + 2) + 2
            out.append("".join("\n" if ch == "\n" else " " for ch in text[i:end]))
            i = end
            continue
        if c == "R" and text.startswith('R"', i) and (i == 0 or not text[i - 1].isalnum()):
            open_paren = text.index("(", i)
            delimiter = ")" + text[i + 2:open_paren] + '"'
            end = text.index(delimiter, open_paren) + len(delimiter)
            out.append('""' + "\n" * text[i:end].count("\n"))
            i = end
            continue
        if c in "\"'" and not (c == "'" and i > 0 and text[i - 1].isalnum()):
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
            continue
        out.append(c)
        if c == "\n":
            line_start = True
        elif not c.isspace():
            line_start = False
        i += 1
    return "".join(out)


def definitions(files):
    """(kind, name, file, first line, last line) of every function, class and struct that is
    defined at namespace or class scope (lambdas and local classes count towards their
    function)."""
    for path in files:
        code = strip_code(path.read_text(encoding="utf-8"))
        stack = []  # (kind, name, first line) of the open braces
        header_start = 0
        for i, c in enumerate(code):
            if c not in "{};":
                continue
            inside_function = any(kind in ("function", "block") for kind, _, _ in stack)
            if c == ";":
                if not inside_function:
                    header_start = i + 1
                continue
            if c == "}":
                kind, name, first = stack.pop() if stack else ("block", "", 0)
                if kind in ("function", "class", "struct"):
                    yield kind, name, path, first, code.count("\n", 0, i) + 1
                if not any(k in ("function", "block") for k, _, _ in stack):
                    header_start = i + 1
                continue
            header = code[header_start:i]
            words = header.split()
            first = code.count("\n", 0, header_start + len(header) - len(header.lstrip())) + 1
            scope_name = "::".join(name for kind, name, _ in stack if kind in ("class", "struct"))
            if inside_function:
                kind, name = "block", ""
            elif "namespace" in words[:2] or header.strip().startswith("extern"):
                kind, name = "namespace", ""
            elif any(w in ("class", "struct", "union") for w in words) and "(" not in header.split(":")[0]:
                keyword = next(w for w in words if w in ("class", "struct", "union"))
                after = words[words.index(keyword) + 1:]
                name = after[0].rstrip(":") if after else "(anonymous)"
                kind = "struct" if keyword != "class" else "class"
            elif words and words[0] == "enum" or "=" in header.split("(")[0]:
                kind, name = "other", ""
            elif "(" in header:
                before = header[:header.index("(")].split()
                name = before[-1] if before else "(lambda)"
                if scope_name and "::" not in name:
                    name = scope_name + "::" + name
                kind = "function"
            else:
                kind, name = "other", ""
            stack.append((kind, name, first))
            header_start = i + 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--top", type=int, default=8, help="how many of the longest to list")
    args = parser.parse_args()
    folders = library_folders()
    lines = {f: sum(non_blank_lines(p) for p in library_files(f)) for f in folders}
    total = sum(lines.values())
    print(f"library code: {len(folders)} libraries, {total} non-blank lines")
    print(f"  {'library folder':28} {'lines':>7} {'share':>7} {'public headers':>15}")
    for folder in sorted(folders, key=lambda f: -lines[f]):
        headers = len(list((folder / "include").glob("**/*.hpp")))
        print(f"  {str(folder.relative_to(ROOT)) + '/':28} {lines[folder]:7d} "
              f"{100.0 * lines[folder] / total:6.1f}% {headers:15d}")
    files = [p for f in folders for p in library_files(f)]
    found = list(definitions(files))
    for title, kinds in (("functions", {"function"}), ("classes and structs", {"class", "struct"})):
        rows = sorted((end - first + 1, name, path, first)
                      for kind, name, path, first, end in found if kind in kinds)
        print(f"longest {title}:")
        for length, name, path, first in reversed(rows[-args.top:]):
            print(f"  {length:5d} lines  {name}  ({path.relative_to(ROOT)}:{first})")


if __name__ == "__main__":
    main()
