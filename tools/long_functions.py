#!/usr/bin/env python3
"""Lists the functions of src/ longer than a limit (default 80 lines, issue 11).

A function is a brace block opened at namespace or class level whose header ends in ')'
(or ') const', 'override', a trailing return type, a constructor's initializer list).
Lambdas and nested blocks count towards the function that holds them. Exit status 1 when
any function is over the limit, so CTest can run it.
"""
import pathlib
import re
import sys


def strip(text):
    # Comments, strings and character literals out, newlines kept.
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            out.append("\n" * text.count("\n", i, j))
            i = n if j < 0 else j + 2
        elif text.startswith('R"(', i):
            j = text.find(')"', i + 3)
            out.append('""' + "\n" * text.count("\n", i, j))
            i = n if j < 0 else j + 2
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


HEADER = re.compile(r"\)\s*(const\s*)?(noexcept\s*)?(override\s*)?(final\s*)?(->\s*[\w:<>,\s*&]+)?$|\)\s*:\s*[\w:]+[({]")


def functions(path):
    text = strip(path.read_text())
    depth, stack, found = 0, [], []
    line = 1
    start_of_stmt = 0
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            header = text[start_of_stmt:i].strip()
            is_function = bool(HEADER.search(header)) and not re.match(r"^(namespace|class|struct|enum|union)\b", header)
            top = all(kind != "function" for kind, _, _ in stack)
            stack.append(("function" if is_function and top else "block", line, header))
            start_of_stmt = i + 1
        elif c == "}":
            if stack:
                kind, begin, header = stack.pop()
                if kind == "function":
                    name = re.sub(r"\s+", " ", header.split("(")[0]).split(" ")[-1]
                    found.append((line - begin + 1, name, begin))
            start_of_stmt = i + 1
        elif c == ";":
            start_of_stmt = i + 1
    return found


def main():
    limit = int(sys.argv[1]) if len(sys.argv) > 1 else 80
    root = pathlib.Path(__file__).resolve().parent.parent / "src"
    long = []
    for path in sorted(root.rglob("*.cpp")):
        for length, name, line in functions(path):
            if length > limit:
                long.append((length, f"{path.relative_to(root.parent)}:{line}", name))
    for length, where, name in sorted(long, reverse=True):
        print(f"{length:5d} lines  {where}  {name}")
    print(f"{len(long)} function(s) of src/ over {limit} lines")
    return 1 if long else 0


if __name__ == "__main__":
    sys.exit(main())
