#!/usr/bin/env python3
"""The real KIT-ML sentences of the arm and head actions (issue 30), chosen by a fixed rule.

  python3 bench/kit_action_sentences.py [--split test] [--tsv OUT.tsv] [--sentences OUT.txt]

The rule, committed on 2026-12-24 before any animation, template or check of these actions
existed, and not to be tuned afterwards: a sentence of the KIT-ML annotations
(../shared/data/kit-ml/kitml_annotations.json) whose motion is in the JL2P split (default: the
test split; the mirrored M... copies are left out, their sentences are the same) belongs to a kind
when its lower-cased words match the kind's pattern below, outside the uses excluded for it. A sentence may belong to several
kinds; it is counted in each. Prints the number of sentences per kind; --tsv writes
KIND<TAB>ID<TAB>SENTENCE lines, --sentences the distinct sentences one a line (what
`jl2p eval-commands --refuse` reads).

Sentences of the test split are for evaluation: never train or tune on them.
"""
import argparse
import json
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
KIT = ROOT.parent / "shared" / "data" / "kit-ml"

# Per kind: the words that name it and the uses of those words that do not (a noun, a body
# part raised, a figure of speech), on the lower-cased sentence (\b: word boundaries). The
# exclusions were drawn from the train split's matches, never from the test split's.
BODY_PART = r"(left |right |both |one |the |his |her |their |its )*(arms?|hands?|feet|foot|legs?|knees?)"
KINDS = {
    "point": (r"\b(points|pointing|pointed|to point)\b", None),
    "reach": (r"\breach(es|ing|ed)?\b", r"\breach(es|ing|ed)? (a|the) point\b"),
    "pick_up": (r"\b(pick(s|ing|ed)?)\b(\s+\w+){0,3}\s+up\b", None),
    "lift": (r"\blift(s|ing|ed)?\b", r"\blift(s|ing|ed)?( up)? " + BODY_PART + r"\b"),
    "wipe": (r"\bwip(e|es|ing|ed)\b", None),
    "throw": (r"\b(throw(s|ing|n)?|threw|toss(es|ing|ed)?)\b", None),
    "punch": (r"\b(punch(es|ing|ed)?|boxing)\b", None),
    "clap": (r"\bclap(s|ping|ped)?\b", None),
    "stretch": (r"\bstretch(es|ing|ed)?\b", None),
    "bend": (r"\b(bend(s|ing)?|bent)\b(\s+\S+){0,3}\s+(over|down|forwards?)\b", None),
    "sit": (r"\b(sit(s|ting)?|sat)\b", None),
    "stand_up": (r"\b(stand(s|ing)?|stood|get(s|ting)?|got)\s+up\b", None),
    "nod": (r"\bnod(s|ding|ded)?\b", None),
    "shake_head": (r"\bshak(e|es|ing)\b.*\bhead\b", None),
    "look": (r"\blook(s|ing|ed)?\b", r"\blook(s|ing|ed)? (like|for|sad|happy)\b"),
}


def belongs(text, include, exclude):
    """Whether `text` names the kind: a match of `include` that no match of `exclude` holds."""
    for match in include.finditer(text):
        if exclude is None or not any(
            e.start() <= match.start() < e.end() for e in exclude.finditer(text)
        ):
            return True
    return False


def sentences(split):
    ids = set((KIT / "splits" / "jl2p" / f"{split}.txt").read_text().split())
    annotations = json.loads((KIT / "kitml_annotations.json").read_text())
    for motion_id in sorted(ids):
        for annotation in annotations.get(motion_id, {}).get("annotations", []):
            yield motion_id, " ".join(annotation["text"].split())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--split", default="test", choices=["train", "val", "test", "gtest"])
    parser.add_argument("--tsv", type=pathlib.Path, help="write KIND<TAB>ID<TAB>SENTENCE lines")
    parser.add_argument("--sentences", type=pathlib.Path, help="write the distinct sentences")
    args = parser.parse_args()
    patterns = {
        kind: (re.compile(include), re.compile(exclude) if exclude else None)
        for kind, (include, exclude) in KINDS.items()
    }
    rows = []
    for motion_id, text in sentences(args.split):
        for kind, (include, exclude) in patterns.items():
            if belongs(text.lower(), include, exclude):
                rows.append((kind, motion_id, text))
    counts = {kind: sum(1 for row in rows if row[0] == kind) for kind in KINDS}
    distinct = sorted({row[2] for row in rows})
    print(f"KIT-ML {args.split} split: {len(distinct)} distinct sentences of the arm and head kinds")
    for kind, count in counts.items():
        print(f"  {kind:11s} {count:4d}")
    for path, lines in ((args.tsv, ["\t".join(row) for row in rows]), (args.sentences, distinct)):
        if path is None:
            continue
        if path.exists():
            sys.exit(f"kit_action_sentences.py: {path} exists; not replaced")
        path.write_text("".join(line + "\n" for line in lines))


if __name__ == "__main__":
    main()
