# Sphinx configuration of haff's documentation site (`make docs`, scripts/docs.sh). The pages are
# the Markdown guides of docs/, README.md and the studies of paper/, read by MyST; scripts/docs.sh
# lays them out in a staging folder with the same relative paths as in the repository, so that
# their links between each other work unchanged, and puts this file at its root.
import os
import sys

project = "haff"
author = "the haff developers"
release = os.environ.get("HAFF_VERSION", "")
extensions = ["myst_parser", "sphinx.ext.autodoc", "sphinx.ext.napoleon", "sphinx.ext.mathjax"]
source_suffix = {".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build"]
myst_enable_extensions = ["dollarmath"]
myst_heading_anchors = 3
html_theme = "alabaster"
html_title = "haff"
html_static_path = []
# The Python API is read from the module's docstrings: the built module must be importable
# (scripts/docs.sh puts BUILD/python on the path).
autodoc_member_order = "bysource"
autodoc_typehints = "description"
napoleon_google_docstring = False
napoleon_numpy_docstring = False
sys.path.insert(0, os.environ.get("HAFF_PYTHONPATH", ""))
