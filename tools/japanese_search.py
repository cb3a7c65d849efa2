"""The Japanese edition's search index: which words a page is found by.

Sphinx splits Japanese text into words with TinySegmenter, a pure-Python scorer that
walks every character; the Japanese edition's pages are still mostly code, numbers and
English names, and that walk was an eighth of the edition's build.  Text with no Japanese
character is split as the English edition splits it (runs of word characters); text with
some goes to TinySegmenter, once per distinct string.

    html_search_options = {"type": "japanese_search.Splitter"}   (book/conf.py)
"""
from __future__ import annotations

import re
from functools import lru_cache

from sphinx.search.ja import BaseSplitter, DefaultSplitter

# kana, CJK ideographs and their punctuation, full-width forms
JAPANESE = re.compile(r"[\u3000-\u30ff\u3400-\u4dbf\u4e00-\u9fff\uf900-\ufaff\uff00-\uffef]")
WORD = re.compile(r"\w+")


class Splitter(BaseSplitter):
    def __init__(self, options: dict[str, str]) -> None:
        super().__init__(options)
        self._segment = lru_cache(maxsize=None)(DefaultSplitter(options).split)

    def split(self, input: str) -> list[str]:
        if JAPANESE.search(input):
            return list(self._segment(input))
        return WORD.findall(input)
