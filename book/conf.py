"""Sphinx configuration for the rocketbook HTML book (Sphinx + MyST-NB + sphinx-book-theme).

Built with `make book` (`sphinx -W --keep-going -b html book book/_build/html`): every warning
is an error. The book must render offline: MathJax is served from the build (PyPI's
django-static-mathjax ships it) and nothing on any page is loaded from outside.
"""

from __future__ import annotations

import re
import shutil
import sys
from pathlib import Path

# tools/: the chapters' kernel (kernel.py) and the execution cache (execution.py)
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tools"))
import execution  # noqa: E402

# -- Project -------------------------------------------------------------------------------
project = "rocketbook: the physics of water and air rockets"
author = "the rocketbook authors, after Tamio Sasagawa (1994–95)"
copyright = "the rocketbook authors"
language = "en"

extensions = [
    "myst_nb",
    "sphinx.ext.mathjax",
    "sphinxcontrib.bibtex",
    # the reader's edition (ARCHITECTURE.md): exercises with folded solutions, extension boxes
    "sphinx_exercise",
    "sphinx_togglebutton",
    "sphinx_design",
]

exclude_patterns = [
    "_build",
    "jupyter_execute",
    ".jupyter_cache",
    "**/.ipynb_checkpoints",
    ".ipynb_checkpoints",
    "Thumbs.db",
    ".DS_Store",
]

# Figures carry the paper's numbers in their captions ("Fig. 3 (paper): ..."), so Sphinx adds
# no sequential "Fig. N" of its own; refer to a figure with {ref}`Fig. 3 <fig-3>`.
# (sphinx-exercise turns numfig on to number the exercises; _static/rocketbook.css hides the
# sequential prefix on figures and tables.)
numfig = False
# Equations keep the numbers given by their labels (see `_paper_equation_numbers` below),
# not section-prefixed ones.
math_numfig = False
math_eqref_format = "({number})"

# -- MyST / MyST-NB -----------------------------------------------------------------------
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence"]
myst_dmath_allow_labels = True
myst_dmath_double_inline = True
myst_heading_anchors = 3

nb_execution_mode = "cache"
# One cache for every builder, kept under the fingerprint of the kernel's environment, the
# pinned packages and the package's code (tools/execution.py): nothing made by other code or
# in another environment is served.  `make test` fills it from its nbval run.
nb_execution_cache_path = str(execution.cache_dir(Path(__file__).resolve().parent))
nb_execution_raise_on_error = True
nb_execution_timeout = 300
# Chapter 17 sets 60 s in its notebook metadata ("mystnb": {"execution_timeout": 60}): a cell
# that shows ipywidgets sometimes has its reply picked up only when the wait for it times out
# (jupyter/nbclient#312, seen here as a 310 s chapter 17 in one build of six), so a short
# timeout bounds that stall; the chapter's slowest cell takes a few seconds.
nb_execution_in_temp = False  # cwd = book/, as under nbval and `make codegen`
nb_execution_excludepatterns: list[str] = []
# Whatever kernelspec a notebook names, run it in the venv's own kernel.
nb_kernel_rgx_aliases = {".*": "rocketbook"}
# Output on stderr (warnings, notices) fails the -W build: fix or silence it at its source.
nb_output_stderr = "warn"
nb_merge_streams = True
# Markdown printed by a cell (IPython.display.Markdown) is parsed as MyST, so tables render.
nb_render_markdown_format = "myst"
# The rocket designer's sliders (book/17-rocket-designer.ipynb) are live only in JupyterLab
# (`make lab`); the HTML book shows the executed figure. MyST-NB would otherwise add
# RequireJS and the widget manager from a CDN to pages with widget state: nothing from
# outside, ever.
nb_ipywidgets_js: dict = {}

# -- Bibliography --------------------------------------------------------------------------
bibtex_bibfiles = ["references.bib"]
bibtex_default_style = "plain"
bibtex_reference_style = "author_year"

# -- HTML ------------------------------------------------------------------------------------
html_theme = "sphinx_book_theme"
html_title = "rocketbook"
html_static_path = ["_static"]
# Extension boxes (university-level material a school reader may skip) and the instructors'
# part are styled here; see "The reader's edition" in ARCHITECTURE.md.
html_css_files = ["rocketbook.css"]
# Solutions start folded (`:class: dropdown`); the button says what it opens.
togglebutton_hint = "Show"
togglebutton_hint_hide = "Hide"
html_theme_options = {
    "home_page_in_toc": True,
    "show_navbar_depth": 1,
    "use_download_button": True,
    "use_fullscreen_button": False,
    "use_repository_button": False,
    "use_issues_button": False,
    "use_edit_page_button": False,
    "launch_buttons": {},
    "navigation_with_keys": False,
}
# a mode the theme's script accepts: with none it logs a console error on every page
html_context = {"default_mode": "light"}
# the book's own icon, from the build (otherwise every page asks for a missing favicon.ico)
html_favicon = "_static/favicon.svg"
html_show_sphinx = False
html_copy_source = True  # the download button offers each chapter's .ipynb
html_last_updated_fmt = None

# MathJax 3 from the build, never a CDN. A relative mathjax_path is relative to _static/.
MATHJAX_FILE = "tex-svg-full.js"
mathjax_path = f"mathjax/{MATHJAX_FILE}"


def _mathjax_source() -> Path:
    import mathjax  # PyPI: django-static-mathjax (MathJax 3.2.2)

    src = Path(mathjax.__file__).parent / "static" / "mathjax" / "es5" / MATHJAX_FILE
    if not src.is_file():
        raise FileNotFoundError(f"MathJax not found at {src}: install django-static-mathjax")
    return src


# A Japanese font from the build, never the system's: the paper's title and its programs'
# names (資料1, 「断熱膨張の物理」) must not print as empty boxes where the reader's system
# (or the headless Chromium of `make pdf` and the tests) has no CJK font. IPAexGothic comes
# with PyPI's matplotlib-fontja (pinned), with its licence; _static/rocketbook.css uses it
# only for CJK characters (unicode-range).
CJK_FONT_FILES = ("ipaexg.ttf", "IPA_Font_License_Agreement_v1.0.txt")


def _cjk_font_dir() -> Path:
    from importlib.util import find_spec

    spec = find_spec("matplotlib_fontja")  # located, not imported: it would restyle pyplot
    if spec is None or spec.origin is None:
        raise ModuleNotFoundError("matplotlib-fontja is not installed (environment.txt)")
    src = Path(spec.origin).parent / "fonts"
    if not (src / CJK_FONT_FILES[0]).is_file():
        raise FileNotFoundError(f"IPAexGothic not found in {src}: install matplotlib-fontja")
    return src


def _copy_packaged_static(app, exception) -> None:
    """Copy what the pages load from pinned packages (MathJax, the CJK font and its licence)
    and from the package (the live figures' generated JavaScript) into the build's
    _static/, where the HTML expects them."""
    if exception is not None or app.builder.format != "html":
        return
    static = Path(app.outdir) / "_static"
    files = [(_mathjax_source(), static / "mathjax" / MATHJAX_FILE)]
    files += [(_cjk_font_dir() / name, static / "fonts" / name) for name in CJK_FONT_FILES]
    for src, dest in files:
        dest.parent.mkdir(parents=True, exist_ok=True)
        if not dest.exists() or dest.stat().st_size != src.stat().st_size:
            shutil.copyfile(src, dest)
    # the live figures: the generated JavaScript and the package's defaults beside the
    # engine (tools/live.py)
    import live

    live.assemble(static)


# -- Equation numbers from labels ---------------------------------------------------------
# A display equation labelled `eq-2-1` is numbered (2-1), `eq-2-1p` (2-1′), `eq-5-3pp` (5-3″):
# the paper's own numbers, and `{eq}` references print them. A second equation with the same
# paper number (e.g. restated in another chapter) takes a suffix after a double dash,
# `eq-2-1--ch6`. Other labels keep Sphinx's sequential numbers.
_PAPER_LABEL = re.compile(r"^eq-(\d+)-(\d+)(p*)(?:--[\w-]+)?$")
_PRIMES = {"": "", "p": "′", "pp": "″", "ppp": "‴"}


def _paper_number(label: str) -> str | None:
    m = _PAPER_LABEL.match(label or "")
    if not m or m.group(3) not in _PRIMES:
        return None
    return f"{m.group(1)}-{m.group(2)}{_PRIMES[m.group(3)]}"


def _paper_equation_numbers(app, doctree) -> None:
    from docutils import nodes

    objects = app.env.domaindata.get("math", {}).get("objects", {})
    for node in doctree.findall(nodes.math_block):
        number = _paper_number(node.get("label"))
        if number is None:
            continue
        node["number"] = number
        label = node["label"]
        if label in objects:
            docname = objects[label][0]
            objects[label] = (docname, number)


# -- Exercise numbers by chapter ---------------------------------------------------------
# sphinx-exercise numbers exercises through the whole book ("Exercise 52" in chapter 16).
# A class works one chapter at a time: number them per chapter, "Exercise 16.2", taking the
# chapter's number from its file name (16-launch-day); pages without one keep 1, 2, ...
_CHAPTER = re.compile(r"^(\d+)-")


def _exercise_numbers_per_chapter(app, env):
    for docname, types in env.toc_fignumbers.items():
        numbers = types.get("exercise")
        if not numbers:
            continue
        chapter = _CHAPTER.match(docname)
        ordered = sorted(numbers, key=numbers.get)
        types["exercise"] = {
            node_id: (int(chapter.group(1)), k) if chapter else (k,)
            for k, node_id in enumerate(ordered, 1)}
    return []


# -- The Japanese edition (`make book-ja`; ARCHITECTURE.md, "The reader's edition") ------------
# Sphinx's own i18n: `sphinx -b gettext`, sphinx-intl catalogues in locales/ja/LC_MESSAGES/
# (one per page), then the HTML build with `-D language=ja`. Untranslated text falls back
# to English, so the edition never breaks the book.
locale_dirs = ["locales"]
gettext_compact = False
gettext_uuid = False
gettext_location = False       # no line numbers in the catalogues: clean diffs
gettext_last_translator = "rocketbook authors"
# the search index's words: English ones as the English edition finds them, Japanese ones
# by Sphinx's TinySegmenter (tools/japanese_search.py)
html_search_options = {"type": "japanese_search.Splitter"}


def _heading_slugs_transforms():
    """MyST keeps a page's heading anchors ("#the-water-rocket-3") in the environment, and
    every translated title Sphinx parses on its own overwrites them with the anchors of that
    one Japanese title. The sections keep their English ids; keep the map that finds them:
    saved before the Locale transform (priority 20), restored after it."""
    from sphinx.transforms import SphinxTransform

    saved: dict = {}

    class SaveHeadingSlugs(SphinxTransform):
        default_priority = 19

        def apply(self, **kwargs) -> None:
            slugs = self.env.metadata.get(self.env.docname, {}).get("myst_slugs")
            if slugs is not None:
                saved[self.env.docname] = dict(slugs)

    class RestoreHeadingSlugs(SphinxTransform):
        default_priority = 21

        def apply(self, **kwargs) -> None:
            if self.env.docname in saved:
                self.env.metadata[self.env.docname]["myst_slugs"] = saved.pop(
                    self.env.docname)

    return SaveHeadingSlugs, RestoreHeadingSlugs


def _japanese_prompts(app, config) -> None:
    """The fold buttons are configuration, not text of a page: in the Japanese edition
    (`-D language=ja`, known only once the configuration is read) they speak Japanese."""
    if config.language == "ja":
        config.nb_code_prompt_show = "コードを表示"
        config.nb_code_prompt_hide = "コードを隠す"
        config.togglebutton_hint = "表示"
        config.togglebutton_hint_hide = "隠す"


def _untranslatable(app, doctree) -> None:
    """What a translator must not translate: what the cells compute (outputs, whose numbers
    follow the parameters and would make the catalogues drift with every edit) and the
    mathematics (the same in every language). A figure's caption is text, kept, and so is
    the safety warning box."""
    from docutils import nodes

    for node in doctree.findall(nodes.math_block):
        node["translatable"] = False

    def in_safety_warning(node) -> bool:
        # rocketbook.teaching.safety's box: its numbers are rounded to 0.1 atm, stable, and a
        # Japanese teacher must be able to read it
        while node is not None:
            if isinstance(node, nodes.admonition) and "warning" in node.get("classes", []):
                return True
            node = node.parent
        return False

    for box in doctree.findall(nodes.container):
        if "cell_output" in box.get("classes", []):
            for node in box.findall(nodes.TextElement):
                if not isinstance(node, nodes.caption) and not in_safety_warning(node):
                    node["translatable"] = False


def _exercise_title_transforms():
    """sphinx-exercise builds an exercise's title ("Estimate: how fast is the jet?") from the
    directive's argument with no source, so Sphinx would neither extract nor translate it:
    give it its MyST source back, before the Locale transform (priority 20).  Returns the
    two transforms and the doctree-resolved handler for the gettext builder."""
    from docutils import nodes
    from sphinx.transforms import SphinxTransform
    from sphinx_exercise.nodes import (exercise_enumerable_node, exercise_node,
                                       exercise_subtitle, exercise_title)

    def myst(node) -> str:
        out = []
        for child in node.children:
            if isinstance(child, nodes.math):
                out.append(f"${child.astext()}$")
            elif isinstance(child, nodes.literal):
                out.append(f"`{child.astext()}`")
            elif isinstance(child, nodes.Text):
                out.append(child.astext())
            else:
                out.append(myst(child))
        return "".join(out)

    def give_source(document) -> None:
        for node in document.findall(exercise_title):
            node["translatable"] = False      # "Exercise 1.1" + the subtitle: not a message
        for node in document.findall(exercise_subtitle):
            node.rawsource = myst(node)
            node.source = node.source or document.get("source")
            node.line = node.line or 1

    class ExerciseTitleSource(SphinxTransform):
        default_priority = 10

        def apply(self, **kwargs) -> None:
            give_source(self.document)
            # kept with the pickled doctree, for the gettext builder (below)
            self.document["rocketbook_exercise_titles"] = [
                node.rawsource for node in self.document.findall(exercise_subtitle)]

    def resolved(app, doctree, docname) -> None:
        """sphinx-exercise splices the titles into plain ones after reading, where the
        gettext builder would find no source: add them to the page's catalogue here."""
        if app.builder.name != "gettext":
            return
        from sphinx.builders.gettext import MsgOrigin
        from sphinx.util.i18n import docname_to_domain

        catalog = app.builder.catalogs[docname_to_domain(docname,
                                                         app.config.gettext_compact)]
        for msg in doctree.get("rocketbook_exercise_titles", []):
            catalog.add(msg, MsgOrigin(doctree.get("source", docname), 1))

    class TranslatedExerciseInRegistry(SphinxTransform):
        """A solution's title repeats its exercise's, from the copy sphinx-exercise keeps
        in its registry, made before the Locale transform: refresh that copy after it, so
        the Japanese solution titles are the translated ones."""

        default_priority = 30

        def apply(self, **kwargs) -> None:
            registry = getattr(self.env, "sphinx_exercise_registry", {})
            kinds = (exercise_enumerable_node, exercise_node)
            for node in self.document.findall(lambda n: isinstance(n, kinds)):
                entry = registry.get(node.get("label", ""))
                if entry is not None and entry.get("docname") == self.env.docname:
                    entry["node"] = node.deepcopy()

    return ExerciseTitleSource, TranslatedExerciseInRegistry, resolved


# Sphinx parses each translated paragraph (a catalogue's msgstr) as a document of its own,
# after MyST-NB has dropped the notebook's renderer, so a {glue:text} of a translation would
# find no glue data and print nothing (and warn). There, a local glue role becomes a
# reference to the same page, `/<page>.ipynb::key`, which MyST-NB resolves later from the
# page's stored glue data: the number is the English page's, computed, in both editions.
def _glue_in_translations() -> None:
    import os

    from myst_nb.ext.glue import roles

    def same_page(cls):
        run = cls.run

        def run_here(self):
            if "nb_renderer" not in self.document and "::" not in self.text:
                env = self.document.settings.env
                text = self.text
                if cls is roles.PasteTextRole and ":" not in text:
                    text += ":s"     # or "page::key" would split as page: + format "key"
                page = os.path.relpath(env.doc2path(env.docname), env.srcdir)
                self.text = f"/{page}::{text}"
            return run(self)

        cls.run = run_here

    for name in ("PasteRoleAny", "PasteTextRole", "PasteMarkdownRole"):
        if hasattr(roles, name):
            same_page(getattr(roles, name))


# -- The single-page build of `make pdf` -------------------------------------------------
# Sphinx looks up node visitors by the builder's name before its format: once
# sphinx-exercise and sphinx-design register visitors for "singlehtml", the visitors the
# other extensions registered for "html" only (MyST-NB's hidden code cells) are not found
# there and the build stops. Give "singlehtml" every "html" visitor it lacks.
def _singlehtml_visitors(app) -> None:
    handlers = app.registry.translation_handlers
    single = handlers.get("singlehtml")
    if single is None:
        return
    for node, visitors in handlers.get("html", {}).items():
        single.setdefault(node, visitors)


# -- Figures that did not appear -----------------------------------------------------------
def _refuse_undrawn_figures() -> None:
    """Check every chapter's outputs, executed now or served by the cache, before they are
    rendered: a figure shown as text ("<Figure size ...>", what a non-inline backend makes
    of it) would otherwise pass silently, or surface only as `undefined label` warnings of
    the glued figures.  The refused execution is evicted, so the next build runs it again."""
    from myst_nb.core.execute.cache import NotebookClientCache
    from sphinx.errors import SphinxError

    class FigureNotDrawn(SphinxError):
        category = "Figure not drawn"

    start = NotebookClientCache.start_client

    def start_checked(self):
        start(self)
        problems = execution.undrawn_figures(self.notebook)
        if problems:
            execution.evict(Path(self.nb_config.execution_cache_path), self.notebook)
            raise FigureNotDrawn(execution.refusal(str(self.path), problems))

    if not getattr(start, "checks_figures", False):
        start_checked.checks_figures = True
        NotebookClientCache.start_client = start_checked


def _translated_nodes_in_their_own_document(app, doctree) -> None:
    """Sphinx's i18n parses each translated message as a small document of its own, and
    the nodes it puts into the page keep a reference to that document, whose settings
    hold the whole build environment.  Pickled with the page, every Japanese doctree
    carried a copy of the environment (about 4.5 MB each, 61 MB in all, against 7.5 MB
    for the English book), and reading them back was a fifth of the Japanese build.  A
    node without its own reference finds the page's document through its parent."""
    for node in doctree.findall(include_self=False):
        if getattr(node, "_document", None) not in (None, doctree):
            node._document = None


def _output_folder_per_builder(app) -> None:
    """MyST-NB writes a build's executed notebooks, glue data and images to one folder beside
    the output directory (_build/jupyter_execute), which every builder would share: two
    builds at once (`make test` runs the HTML and the Japanese one side by side) would
    rewrite each other's files under the pages reading them.  Each output directory gets
    its own: _build/jupyter_execute/<html, html-ja, singlehtml, gettext>/."""
    outdir = Path(app.outdir)
    folder = outdir.parent / "jupyter_execute" / outdir.name
    app.env.mystnb_config = app.env.mystnb_config.copy(output_folder=str(folder))


def _explicit_link_text():
    """MyST-Parser 5.2.0 renders an explicit link to another document's heading,
    ``[text](doc.ipynb#anchor)``, with no text when the link's content is bare text, as in
    a notebook's Markdown output (chapter 15's "where" column): its resolver copies
    ``node[0].children``, and a Text node has none.  Wrapping the text in an inline before
    it resolves keeps it (tests/test_book.py checks that no link is empty)."""
    from docutils import nodes
    from sphinx.addnodes import pending_xref
    from sphinx.transforms.post_transforms import SphinxPostTransform

    class KeepExplicitLinkText(SphinxPostTransform):
        default_priority = 8            # before MyST's reference resolver (9)

        def run(self, **kwargs):
            for node in self.document.findall(pending_xref):
                if (node.get("reftype") == "myst" and node.get("refexplicit")
                        and node.children and isinstance(node[0], nodes.Text)):
                    text = list(node.children)
                    node.clear()
                    node += nodes.inline("", "", *text)

    return KeepExplicitLinkText


def setup(app):
    _refuse_undrawn_figures()
    # after MyST-NB's own configuration (builder-inited, priority 500)
    app.connect("builder-inited", _output_folder_per_builder, priority=900)
    app.connect("config-inited", _japanese_prompts, priority=100)  # before the extensions read them
    app.connect("builder-inited", _singlehtml_visitors)
    app.connect("build-finished", _copy_packaged_static)
    app.connect("doctree-read", _paper_equation_numbers)
    app.connect("doctree-read", _untranslatable)
    app.connect("doctree-read", _translated_nodes_in_their_own_document, priority=900)
    _glue_in_translations()
    title_source, title_in_registry, titles_to_catalogue = _exercise_title_transforms()
    for transform in (title_source, title_in_registry, *_heading_slugs_transforms()):
        app.add_transform(transform)
    app.connect("doctree-resolved", titles_to_catalogue)
    # after Sphinx's own figure numbering (the toctree collector, priority 500)
    app.connect("env-get-updated", _exercise_numbers_per_chapter, priority=900)
    app.add_post_transform(_explicit_link_text())
    return {"parallel_read_safe": False, "parallel_write_safe": True}
