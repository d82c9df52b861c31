"""Everything the project writes cites what a user can open: every document, script or source
file named in the shipped docs (the tracked .md files), in the scripts that write out/ (their
text becomes out/paper/summary.md, coupling.md, ...) and in the generated documents themselves
(when a demo has written them) is a file of the repository or one the scripts write; no bare
placeholder is left."""
import re
import subprocess

from conftest import ROOT

# A file name as prose cites it: optional folders, a stem, a document or code extension.
CITED = re.compile(r"(?<![\w./-])((?:[\w.-]+/)*[\w-]+\.(?:md|py|rs|toml))(?![\w/])")
# A placeholder left for a reference to be filled in later.
PLACEHOLDER = re.compile(r"\bREFERENCE\b|…[A-Za-z]")
# What the scripts write into their output folder: `(out / "name.md").write_text(...)`.
WRITTEN = re.compile(r"/ \"([\w.-]+\.md)\"\)\.write_text")
# What the master writes into an output folder (`cosim-master bench`): `dir.join("name.md")`.
WRITTEN_RS = re.compile(r"\.join\(\"([\w.-]+\.md)\"\)")


def tracked():
    out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True, capture_output=True)
    return [p for p in out.stdout.decode().split("\0") if p and (ROOT / p).is_file()]


def sources(files):
    """(path shown, text) of every text that documents or writes documentation."""
    shipped = [p for p in files if p.endswith(".md") or p.startswith("scripts/")]
    generated = sorted((ROOT / "out").glob("*/*.md")) if (ROOT / "out").is_dir() else []
    return ([(p, (ROOT / p).read_text(errors="replace")) for p in shipped] +
            [(str(g.relative_to(ROOT)), g.read_text(errors="replace")) for g in generated])


def written_by_scripts(files):
    names = set()
    for p in files:
        if p.startswith("scripts/") and p.endswith(".py"):
            names.update(WRITTEN.findall((ROOT / p).read_text()))
        if p.startswith("master/src/") and p.endswith(".rs"):
            names.update(WRITTEN_RS.findall((ROOT / p).read_text()))
    return names


def resolves(name, cited_in, files, written):
    """A repository path (from the root, the citing file's folder or its crate), the end of
    one (`src/active.rs` in a paragraph on a crate), a tracked file's name, or a document the
    scripts write."""
    paths = set(files)
    here = cited_in.rsplit("/", 1)[0] if "/" in cited_in else ""
    if name in paths or f"{here}/{name}" in paths:
        return True
    if any(p.endswith("/" + name) or p.rsplit("/", 1)[-1] == name for p in paths):
        return True
    return name.rsplit("/", 1)[-1] in written


def broken_citations(texts, files, written):
    bad = []
    for path, text in texts:
        for m in CITED.finditer(text):
            if not resolves(m.group(1), path, files, written):
                line = text.count("\n", 0, m.start()) + 1
                bad.append(f"{path}:{line}: {m.group(1)}")
    return bad


def test_every_cited_file_is_in_the_repository_or_written_by_the_scripts():
    files = tracked()
    bad = broken_citations(sources(files), files, written_by_scripts(files))
    assert not bad, "cited but not in the repository:\n" + "\n".join(bad)


def test_no_placeholder_is_left_in_what_the_project_writes():
    bad = [f"{path}:{text.count(chr(10), 0, m.start()) + 1}: {m.group(0)}"
           for path, text in sources(tracked()) for m in PLACEHOLDER.finditer(text)]
    assert not bad, bad


def test_the_check_finds_a_missing_file_and_a_placeholder():
    files = ["docs/a.md", "fmu-x/src/lib.rs", "scripts/s.py"]
    texts = [("docs/a.md", "see REFERENCE.md and\n`src/lib.rs`, `x/lib.rs`, s.py"),
             ("fmu-x/README.md", "`src/lib.rs`, summary.md, scripts/gone.py, src/main.rs")]
    assert broken_citations(texts, files, {"summary.md"}) == [
        "docs/a.md:1: REFERENCE.md", "docs/a.md:2: x/lib.rs", "fmu-x/README.md:1: scripts/gone.py",
        "fmu-x/README.md:1: src/main.rs"]
    assert PLACEHOLDER.search("(muscle forces add hundreds of N·m; REFERENCE)")
    assert PLACEHOLDER.search("…hundreds of N·m")
