#!/usr/bin/env python3
"""The page's fonts cut down to the characters ShadeLab can show (a build step of the web
edition, web.cmake). The desktop reads the whole installed faces; the page would download
6.9 MB of them, most of it kanji no lesson uses. Kept: every character of the shipped lessons,
scenes and models and of the program's own text (its sources), and whole blocks that text
typed or generated at run time may draw from (ASCII and Latin-1, Greek, punctuation, super-
and subscripts, arrows and mathematical operators, kana, CJK punctuation, full-width forms).

    subset_fonts.py --text DIR... --font IN OUT [--font IN OUT ...] [--list FILE]

--list writes the kept code points, one U+XXXX per line, for the browser test to check.
"""
import argparse
import os
import sys

from fontTools import subset

# Blocks kept whole (inclusive ranges): what a user or a number formatter may produce.
BLOCKS = [
    (0x0020, 0x007E),  # ASCII
    (0x00A0, 0x00FF),  # Latin-1 (· ° × ²)
    (0x0370, 0x03FF),  # Greek
    (0x2000, 0x206F),  # General punctuation (– “ ” …)
    (0x2070, 0x209F),  # Superscripts and subscripts
    (0x2190, 0x22FF),  # Arrows, mathematical operators
    (0x25A0, 0x25FF),  # Geometric shapes (▶ ■)
    (0x3000, 0x303F),  # CJK symbols and punctuation (、。「」)
    (0x3040, 0x30FF),  # Hiragana, Katakana
    (0xFF00, 0xFFEF),  # Full-width forms (digits a student may type)
]

TEXT_SUFFIXES = (".json", ".cpp", ".h", ".obj", ".mtl", ".html", ".js")


def text_characters(dirs):
    chars = set()
    for top in dirs:
        for folder, _, files in os.walk(top):
            for name in files:
                if not name.endswith(TEXT_SUFFIXES):
                    continue
                path = os.path.join(folder, name)
                with open(path, encoding="utf-8", errors="ignore") as f:
                    chars.update(ord(c) for c in f.read() if ord(c) >= 0x20)
    return chars


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--text", nargs="+", required=True, help="folders whose text is shown")
    p.add_argument("--font", nargs=2, action="append", required=True, metavar=("IN", "OUT"))
    p.add_argument("--list", help="write the kept code points here")
    a = p.parse_args()

    keep = text_characters(a.text)
    for lo, hi in BLOCKS:
        keep.update(range(lo, hi + 1))
    for src, dst in a.font:
        options = subset.Options()
        options.layout_features = []  # ImGui draws glyphs one by one: no shaping tables
        options.hinting = False  # stb_truetype ignores hinting
        options.name_IDs = ["*"]
        options.notdef_outline = True
        font = subset.load_font(src, options)
        s = subset.Subsetter(options)
        s.populate(unicodes=keep)
        s.subset(font)
        tmp = dst + ".tmp"
        subset.save_font(font, tmp, options)
        os.replace(tmp, dst)
        print(f"subset_fonts: {os.path.basename(src)} {os.path.getsize(src)} -> "
              f"{os.path.getsize(dst)} bytes", file=sys.stderr)
    if a.list:
        with open(a.list, "w", encoding="ascii") as f:
            f.writelines(f"U+{c:04X}\n" for c in sorted(keep))


if __name__ == "__main__":
    main()
