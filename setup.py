"""Packaging beyond what pyproject.toml can say: the course's lessons/ and maps/ stay top-level
folders of the repository (lessons refer to maps as ``../maps/...``) and are installed as the
data packages ``intercept.lessons`` and ``intercept.maps``, side by side, so the same relative
paths hold in a clone and after ``pip install .``. Every other package is found by name, so a
new subpackage needs no edit here."""

from setuptools import find_packages, setup

DATA_FOLDERS = {"intercept.lessons": "lessons", "intercept.maps": "maps"}

setup(
    packages=find_packages(include=["planners*", "game*", "tui*", "intercept*", "assets*"])
    + list(DATA_FOLDERS),
    package_dir=DATA_FOLDERS,
    package_data={"": ["*.tcss", "*.md", "*.txt", "*.toml", "*.png", "*.ttf", "*.py"],
                  "intercept.lessons": ["*.md", "skeleton/*.py"],
                  "intercept.maps": ["*.txt", "*.toml", "*.png", "*.map"]},
)
