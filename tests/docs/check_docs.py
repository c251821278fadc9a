#!/usr/bin/env python3
"""Every JSON block and every `drft ...` command in README.md and docs/*.md must work.

JSON blocks (```json fences) must parse. Each drft command must name a subcommand that exists and only
options that its --help lists; a command with no placeholder (CONFIG.json, DIR, N, KEY=VALUE, ...) and
every file it names present is run with --dry-run (the config and the files it names are read and
checked, nothing runs) and must exit 0, unless the line or its table row shows the error it is meant to
produce (it then must exit 2). Usage: check_docs.py DRFT_BINARY SOURCE_DIR | check_docs.py DRFT_BINARY --self-test
"""
import json
import os
import re
import shlex
import subprocess
import sys

DRY_RUN = {"run", "map", "calibrate", "dem bed", "dem impact", "dem intrude", "dem map", "dem export-lammps"}
UPPER_WORD = re.compile(r"(^|[/=])[A-Z][A-Z0-9_]*([./=]|\.\.\.|$)")


def is_placeholder(token):
    """CONFIG.json, DIR, N, K=V, bed=BED, [-o, DIR], a|b, ...; not a JSON value such as gravity=["earth"]."""
    if "=" in token and token.split("=", 1)[1][:1] in "[{\"":
        return False
    return bool(UPPER_WORD.search(token)) or "..." in token or token[:1] in "[<" or token[-1:] in "]>" or (
        "|" in token)
COMMAND = re.compile(r"^(?:\$\s+)?(?:mpirun\s+-np\s+\S+\s+)?(?:build/)?drft\s")


def fences(path):
    """(language, first line number, lines) of every fenced block."""
    out, lang, start, body = [], None, 0, None
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            s = line.rstrip("\n")
            if s.lstrip().startswith("```"):
                if body is None:
                    lang, start, body = s.strip()[3:].strip(), n + 1, []
                else:
                    out.append((lang, start, body))
                    body = None
            elif body is not None:
                body.append(s)
    return out


def inline_commands(path):
    """(line number, text) of inline `drft ...` code spans outside fences."""
    out, in_fence = [], False
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            if line.lstrip().startswith("```"):
                in_fence = not in_fence
                continue
            if in_fence:
                continue
            for m in re.finditer(r"`([^`]+)`", line):
                if COMMAND.match(m.group(1)):
                    out.append((n, m.group(1), line))
    return out


def commands(path):
    found = inline_commands(path)
    for lang, start, body in fences(path):
        if lang not in ("", "sh", "bash", "console", "shell"):
            continue
        for i, line in enumerate(body):
            text = re.split(r"\s#|\s{3,}", line.strip())[0].strip()  # drop a trailing note
            if COMMAND.match(text):
                found.append((start + i, text, line))
    return found


class Checker:
    def __init__(self, drft, root):
        self.drft, self.root, self.helps, self.failures, self.ran, self.checked = drft, root, {}, [], 0, 0

    def fail(self, where, msg):
        self.failures.append(f"{where}: {msg}")

    def help_text(self, sub):
        if sub not in self.helps:
            r = subprocess.run([self.drft] + sub.split() + ["--help"], capture_output=True, text=True, cwd=self.root)
            self.helps[sub] = r.stdout if r.returncode == 0 else None
        return self.helps[sub]

    def check_json(self, where, body):
        try:
            json.loads("\n".join(body))
        except json.JSONDecodeError as e:
            self.fail(where, f"JSON block does not parse: {e}")

    def subcommand(self, args):
        if not args:
            return None
        if args[0] == "dem" and len(args) > 1:
            return "dem " + args[1]
        return args[0]

    def check_command(self, where, text, context):
        try:
            tokens = shlex.split(text.replace("$ ", "", 1))
        except ValueError as e:
            self.fail(where, f"cannot split {text!r}: {e}")
            return
        while tokens and tokens[0] != "drft" and not tokens[0].endswith("/drft"):
            tokens.pop(0)
        args = tokens[1:]
        sub = self.subcommand(args)
        self.checked += 1
        if sub is None or args[0].startswith("-"):
            return
        help_text = self.help_text(sub)
        if help_text is None:
            self.fail(where, f"`drft {sub}` is not a command ({text})")
            return
        for a in args:
            opt = a.split("=")[0]
            if re.match(r"^--?[a-zA-Z][\w-]*$", opt) and not re.search(r"(^|[\s,])" + re.escape(opt) + r"\b", help_text):
                self.fail(where, f"`drft {sub}` has no option {opt} ({text})")
        concrete = not any(is_placeholder(a) for a in args)
        positional = [a for a in args[len(sub.split()):] if not a.startswith("-")]
        if not concrete or not positional or sub not in DRY_RUN or "--help" in args:
            return  # a synopsis, or the command named in prose
        produced = [a.split("=", 1)[1] for a in args if "=" in a and a.split("=", 1)[1].startswith("out/")]
        if any(not os.path.exists(os.path.join(self.root, f)) for f in produced):
            return  # reads the output of an earlier command (a calibrated medium in out/): options checked only
        files = positional[:1]  # the config; other file names may be outputs (-o MEDIUM.json)
        if not all(os.path.exists(os.path.join(self.root, f)) for f in files):
            self.fail(where, f"names a file that does not exist ({text})")
            return
        want = 2 if re.search(r"\berror\b|exit(s)? (status )?2|refused|rejected", context) else 0
        r = subprocess.run([self.drft] + args + ["--dry-run", "-q"], capture_output=True, text=True, cwd=self.root)
        self.ran += 1
        if os.environ.get("DOCS_CHECK_VERBOSE"):
            print(f"  ran {where}: {' '.join(args)} -> {r.returncode}")
        if r.returncode != want:
            self.fail(where, f"exit {r.returncode}, expected {want}: {text}\n    {r.stderr.strip()}")


def self_test(drft):
    """The checker must catch a broken example: a JSON block that does not parse, an option a command
    does not have, a config that does not exist, and a command whose config is bad."""
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        os.makedirs(os.path.join(d, "docs"))
        with open(os.path.join(d, "bad.json"), "w") as f:
            f.write('{"gravity": "earth", "launch": {"froude": 5, "angle_deg": 95}}')
        with open(os.path.join(d, "README.md"), "w") as f:
            f.write("```json\n{ \"a\": 1, // comment\n}\n```\n\n"
                    "```\ndrft map paper.json --no-such-option\ndrft run missing.json -o out\n```\n\n"
                    "Run `drft run bad.json -o out` to see the example.\n")
        c = run_checks(drft, d)
        kinds = ["does not parse", "has no option --no-such-option", "does not exist", "exit 2, expected 0"]
        missing = [k for k in kinds if not any(k in f for f in c.failures)]
        print(f"self test: {len(c.failures)} problems found in a broken page; missing kinds: {missing}")
        # five problems: the two above plus paper.json and missing.json not existing, and bad.json refused
        return 1 if missing or len(c.failures) != 5 else 0


def run_checks(drft, root):
    docs = [os.path.join(root, "README.md")] + sorted(
        os.path.join(root, "docs", f) for f in os.listdir(os.path.join(root, "docs")) if f.endswith(".md"))
    c = Checker(drft, root)
    c.blocks = 0
    for path in docs:
        rel = os.path.relpath(path, root)
        for lang, start, body in fences(path):
            if lang == "json":
                c.blocks += 1
                c.check_json(f"{rel}:{start}", body)
        for n, text, context in commands(path):
            c.check_command(f"{rel}:{n}", text, context)
    return c


def subcommands(c, prefix=""):
    """Every subcommand listed by --help, depth first ("run", "dem bed", ...)."""
    text = c.help_text(prefix) if prefix else subprocess.run([c.drft, "--help"], capture_output=True, text=True).stdout
    names = re.findall(r"^  ([a-z][\w-]*)\s{2,}", (text or "").split("Subcommands:")[-1], re.M) if "Subcommands:" in (
        text or "") else []
    out = []
    for n in names:
        full = (prefix + " " + n).strip()
        out.append(full)
        out.extend(subcommands(c, full))
    return out


def check_help_examples(c):
    """The Example lines of every subcommand's --help are examples too."""
    for sub in subcommands(c):
        for line in (c.help_text(sub) or "").splitlines():
            text = re.split(r"\s#|\s{3,}", line.strip())[0].strip()  # drop a trailing note
            if COMMAND.match(text):
                c.check_command(f"drft {sub} --help", text, line)


def tracked_text_files(root):
    r = subprocess.run(["git", "ls-files"], capture_output=True, text=True, cwd=root)
    names = r.stdout.split() if r.returncode == 0 else []
    keep = re.compile(r"\.(cpp|hpp|h|md|sh|py|json|cmake|txt|js|in)$")
    return [n for n in names if keep.search(n) and "node_modules" not in n and not n.startswith("tests/data/")]


def check_citations(c, root):
    """A reader with only the repository can follow every reference: `design §N` has a row in
    docs/physics.md section 10, `Dn` a row in section 9, `docs/X.md §N` a heading "## N." in X.md, and
    nothing cites the design notes' own files."""
    physics = open(os.path.join(root, "docs", "physics.md"), encoding="utf-8").read()
    rows = set(re.findall(r"^\| design §([\d.]+) \|", physics, re.M))
    decisions = set(re.findall(r"^\| D(\d+) \|", physics, re.M))
    headings = {}
    for path in tracked_text_files(root):
        try:
            text = open(os.path.join(root, path), encoding="utf-8").read()
        except (UnicodeDecodeError, FileNotFoundError):
            continue
        for n, line in enumerate(text.splitlines(), 1):
            where = f"{path}:{n}"
            if path != "docs/physics.md" or not line.startswith("| design §"):
                for group in re.findall(r"design (§[\d.]*\d(?:(?:, | and | / |-)§[\d.]*\d)*)", line):
                    for sec in re.findall(r"§([\d.]*\d)", group):
                        if sec not in rows:
                            c.fail(where, f"cites design §{sec}, which docs/physics.md section 10 does not carry")
            for d in re.findall(r"\bD(\d{1,2})\b", line):
                if d not in decisions and re.search(r"physics\.md D|\(D\d|, D\d|D\d+[,:)]|decision", line):
                    c.fail(where, f"cites D{d}, which docs/physics.md section 9 does not carry")
            for doc, sec in re.findall(r"docs/(\w+)\.md,? §\s?(\d+)", line):
                if doc not in headings:
                    f = os.path.join(root, "docs", doc + ".md")
                    headings[doc] = set(re.findall(r"^##\s+(\d+)\.", open(f, encoding="utf-8").read(), re.M)) if (
                        os.path.exists(f)) else set()
                if sec not in headings[doc]:
                    c.fail(where, f"cites docs/{doc}.md §{sec}, which has no section {sec}")
            if re.search(r"\b(style|architecture)\.md\s*§|\bstyle\.md\b|(?<!docs/)\bphysics\.md\s*§", line):
                c.fail(where, "cites a section of a design note that is not in the repository")


def main():
    drft = os.path.abspath(sys.argv[1])
    if sys.argv[2] == "--self-test":
        return self_test(drft)
    root = sys.argv[2]
    c = run_checks(drft, root)
    check_help_examples(c)
    check_citations(c, root)
    blocks = c.blocks
    print(f"docs check: {blocks} JSON blocks, {c.checked} drft commands ({c.ran} run with --dry-run), "
          f"{len(c.failures)} problems")
    for f in c.failures:
        print("  " + f)
    return 1 if c.failures else 0


if __name__ == "__main__":
    sys.exit(main())
