#!/usr/bin/env python3
"""Runs every block of README.md and docs/*.md marked runnable; fails naming the file and
line of each block that exits non-zero.

A ```sh or ```python block is runnable when the line just before its fence is

    <!-- runnable -->

or the same with options after a colon:

    <!-- runnable: "OLD" -> "NEW" setup "COMMAND" -->

"OLD" -> "NEW" (any number of them) replaces OLD by NEW in the block before it runs, so
that a block that says a long run runs a short one; each OLD must occur in the block.
setup "COMMAND" runs the shell command first, for a file the block reads that no
runnable block of its page makes. Inside the quotes, \\" is a quote and \\\\ a backslash.

The blocks of one page run in order in one fresh temporary folder, removed afterwards,
so that a block may read what an earlier block of its page wrote. The folder holds a
copy of scenes/ and build/granclock, a link to the program under test, whose folder is
also first on PATH. Shell blocks run under bash with -e and pipefail, python blocks
under the system's /usr/bin/python3 (where Debian's python3-h5py and python3-ase are).

usage: run_doc_blocks.py GRANCLOCK SOURCE_DIR
"""

import dataclasses
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

SYSTEM_PYTHON = "/usr/bin/python3"
INTERPRETERS = {"sh": ["bash", "-e", "-o", "pipefail", "-s"], "python": [SYSTEM_PYTHON, "-"]}
# No block may take longer: the whole test has to stay within a few minutes.
BLOCK_TIMEOUT_S = 120

MARKER = re.compile(r"^\s*<!--\s*runnable\s*(?::(?P<options>.*?))?-->\s*$")
FENCE = re.compile(r"^(?P<indent>\s*)```(?P<language>[\w-]*)\s*$")
QUOTED = r'"((?:[^"\\]|\\.)*)"'
SUBSTITUTION = re.compile(QUOTED + r"\s*->\s*" + QUOTED)
SETUP = re.compile(r"setup\s+" + QUOTED)


class MarkerError(Exception):
    pass


@dataclasses.dataclass
class Block:
    page: str  # relative to the source folder
    line: int  # of the opening fence, counted from 1
    language: str
    code: str
    setup: str = ""

    def where(self):
        return f"{self.page}:{self.line}"


def unquote(text):
    return re.sub(r"\\(.)", r"\1", text)


def apply_options(block, options):
    """Applies the marker's substitutions to the block and takes its setup command, the
    options read from left to right."""
    position = 0
    while options[position:].strip():
        position += len(options[position:]) - len(options[position:].lstrip())
        if substitution := SUBSTITUTION.match(options, position):
            old, new = (unquote(text) for text in substitution.groups())
            if old not in block.code:
                raise MarkerError(f'"{old}" does not occur in the block')
            block.code = block.code.replace(old, new)
            position = substitution.end()
        elif (setup := SETUP.match(options, position)) and not block.setup:
            block.setup = unquote(setup[1])
            position = setup.end()
        else:
            raise MarkerError(f"cannot read the option {options[position:].strip()!r}")


def closing_fence(lines, start, indent):
    """The index of the line that closes the fence opened at lines[start]."""
    for k in range(start + 1, len(lines)):
        if lines[k].rstrip() == indent + "```":
            return k
    raise MarkerError(f"{start + 1}: the fence is never closed")


def marked_block(name, lines, k, end, fence, options):
    """The block whose fence opens at lines[k] and closes at lines[end], options applied."""
    if fence["language"] not in INTERPRETERS:
        raise MarkerError(f"{k + 1}: a runnable block must be sh or python")
    indent = len(fence["indent"])
    code = "\n".join(line[indent:] for line in lines[k + 1 : end]) + "\n"
    block = Block(name, k + 1, fence["language"], code)
    try:
        apply_options(block, options)
    except MarkerError as e:
        raise MarkerError(f"{k}: {e}") from None
    return block


def runnable_blocks(page, name):
    """The marked blocks of one page, in order; a marker that marks no block it can run
    is an error, so that a stale marker cannot pass silently."""
    lines = page.read_text(encoding="utf-8").splitlines()
    blocks, k = [], 0
    try:
        while k < len(lines):
            fence = FENCE.match(lines[k])
            if not fence:
                next_is_fence = k + 1 < len(lines) and FENCE.match(lines[k + 1])
                if MARKER.match(lines[k]) and not next_is_fence:
                    raise MarkerError(f"{k + 1}: a runnable marker not followed by a fence")
                k += 1
                continue
            end = closing_fence(lines, k, fence["indent"])
            if marker := (MARKER.match(lines[k - 1]) if k > 0 else None):
                blocks.append(marked_block(name, lines, k, end, fence, marker["options"] or ""))
            k = end + 1
    except MarkerError as e:
        raise MarkerError(f"{name}:{e}") from None
    return blocks


def prepare_folder(folder, granclock, source_dir):
    """What the blocks take for granted: the scenes, and the program at build/granclock."""
    shutil.copytree(source_dir / "scenes", folder / "scenes")
    (folder / "build").mkdir()
    (folder / "build" / "granclock").symlink_to(granclock)


def run(command, stdin, folder, env):
    """Exit code and output of one command, or None for the code of one that timed out."""
    try:
        done = subprocess.run(command, input=stdin, cwd=folder, env=env, text=True,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              timeout=BLOCK_TIMEOUT_S)
        return done.returncode, done.stdout
    except subprocess.TimeoutExpired as e:
        output = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else e.stdout
        return None, (output or "") + f"\n(stopped after {BLOCK_TIMEOUT_S} s)\n"


def run_block(block, folder, env):
    """None when the block passed, else what went wrong."""
    if block.setup:
        code, output = run(INTERPRETERS["sh"], block.setup + "\n", folder, env)
        if code != 0:
            return f"its setup command {block.setup!r} exited {code}:\n{output}"
    code, output = run(INTERPRETERS[block.language], block.code, folder, env)
    if code != 0:
        return f"exited {code}:\n{block.code}--- output ---\n{output}"
    return None


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    granclock = pathlib.Path(argv[1]).resolve()
    source_dir = pathlib.Path(argv[2]).resolve()
    pages = [source_dir / "README.md"] + sorted((source_dir / "docs").glob("*.md"))
    try:
        blocks = [runnable_blocks(page, str(page.relative_to(source_dir))) for page in pages]
    except MarkerError as e:
        sys.exit(f"run_doc_blocks: {e}")
    env = dict(os.environ, PATH=f"{granclock.parent}{os.pathsep}{os.environ.get('PATH', '')}")
    started, ran, failures = time.monotonic(), 0, []
    for page_blocks in blocks:
        if not page_blocks:
            continue
        with tempfile.TemporaryDirectory(prefix="granclock-docs-") as name:
            folder = pathlib.Path(name)
            prepare_folder(folder, granclock, source_dir)
            for block in page_blocks:
                block_started = time.monotonic()
                failure = run_block(block, folder, env)
                ran += 1
                seconds = time.monotonic() - block_started
                print(f"{block.where()}: {'FAILED' if failure else 'ok'} ({seconds:.1f} s)",
                      flush=True)
                if failure:
                    failures.append(f"{block.where()}: the {block.language} block {failure}")
    print(f"{ran} runnable blocks, {len(failures)} failed, {time.monotonic() - started:.0f} s")
    for failure in failures:
        print("\n" + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
