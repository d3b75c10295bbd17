#!/usr/bin/env python3
"""Puts back the tables a wasm module's exports name, after wasm-opt.

Binaryen's wasm-opt before version 116 writes every exported table as
table 0. wasm-bindgen's module has two tables, the functions' (funcref)
and its JavaScript objects' (externref, exported as
`__wbindgen_externrefs`), so the page's glue would be handed the wrong
one and could not start. This compares the exports of the module before
and after optimising and, for each exported table, points the export
back at the table of the same type and size. It changes nothing else,
and says what it changed.

    table_exports.py BEFORE.wasm AFTER.wasm   # rewrites AFTER.wasm
"""

import sys


def leb(data, at):
    """An unsigned LEB128 at `at`: (value, the offset after it)."""
    value, shift = 0, 0
    while True:
        b = data[at]
        at += 1
        value |= (b & 0x7F) << shift
        shift += 7
        if b < 0x80:
            return value, at


def sections(data):
    """(id, payload start, payload end) of each section."""
    if data[:4] != b"\0asm":
        raise ValueError("not a wasm module")
    at = 8
    while at < len(data):
        sid = data[at]
        size, start = leb(data, at + 1)
        yield sid, start, start + size
        at = start + size


def tables(data):
    """The type and the limits of each table, in order."""
    out = []
    for sid, start, _ in sections(data):
        if sid != 4:
            continue
        count, at = leb(data, start)
        for _ in range(count):
            kind = data[at]
            flags = data[at + 1]
            low, at = leb(data, at + 2)
            high = None
            if flags & 1:
                high, at = leb(data, at)
            out.append((kind, low, high))
    return out


def imports_tables(data):
    """Whether the module imports a table (the indices would then start
    after the imports; wasm-bindgen's modules import none)."""
    for sid, start, _ in sections(data):
        if sid != 2:
            continue
        count, at = leb(data, start)
        for _ in range(count):
            for _ in range(2):
                length, at = leb(data, at)
                at += length
            kind = data[at]
            at += 1
            if kind == 0:
                _, at = leb(data, at)
            elif kind == 1:
                return True
            elif kind == 2:
                flags = data[at]
                _, at = leb(data, at + 1)
                if flags & 1:
                    _, at = leb(data, at)
            elif kind == 3:
                at += 2
            elif kind == 4:
                _, at = leb(data, at + 1)
            else:
                raise SystemExit(f"table_exports.py: an import of unknown kind {kind}")
    return False


def table_exports(data):
    """Each exported table: (name, its index, the offset of the index)."""
    out = []
    for sid, start, _ in sections(data):
        if sid != 7:
            continue
        count, at = leb(data, start)
        for _ in range(count):
            length, at = leb(data, at)
            name = data[at:at + length].decode("utf-8")
            at += length
            kind = data[at]
            index, after = leb(data, at + 1)
            if kind == 1:
                out.append((name, index, at + 1, after - at - 1))
            at = after
    return out


def main(before_path, after_path):
    before = open(before_path, "rb").read()
    after = bytearray(open(after_path, "rb").read())
    if imports_tables(before) or imports_tables(after):
        raise SystemExit("table_exports.py: the module imports a table; not handled")
    old_tables, new_tables = tables(before), tables(after)
    old_index = {name: index for name, index, _, _ in table_exports(before)}
    for name, index, offset, width in table_exports(after):
        want = old_tables[old_index[name]]
        if new_tables[index] == want:
            continue
        matches = [i for i, t in enumerate(new_tables) if t == want]
        if len(matches) != 1 or matches[0] >= 0x80 or width != 1:
            raise SystemExit(
                f"table_exports.py: cannot tell which table `{name}` is in {after_path}"
            )
        after[offset] = matches[0]
        print(f"table_exports.py: `{name}` points at table {matches[0]} again (wasm-opt wrote {index})")
    open(after_path, "wb").write(after)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2])
