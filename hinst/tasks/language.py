"""Command understanding without a model: tokenize, strip politeness, lemmatize, match the graph.

Paper: Experimental Section, "Task Planning and Task Graph": "natural language processing (NLP) was
utilized to extract verbs and nouns from the abstract human instructions ... The extracted verbs
were matched within the task graph ..., while the nouns were matched with objects in the graph."
SPEC 8. The paper does not say which NLP it used; there is no model here (nothing may be
downloaded), only rules:

1. lowercase, split into words and punctuation, expand contractions (``I'd`` -> ``i would``);
2. drop polite phrasings ("could you please", "I'd like", "would you mind", "please", ...);
3. lemmatize each word with a small rule set (plurals, ``-ing``/``-ed``, irregular verbs) that
   prefers a lemma the graph knows (``serving`` -> ``serve`` because ``serve`` is an alias);
4. match the longest run of lemmas against the graph's names and aliases (so "box of medicine" and
   "cup of water" win over "box" and "cup"): a task phrase is a *verb* (it may also be a noun such
   as "breakfast"), an object phrase is a *noun*; numbers count the next object ("two eggs");
5. the rest are stopwords, or unknown words the planner reports.

Matches are grouped into segments, one per task, in the order of the command ("pour water and then
bring me my pills" gives two). :func:`parse` returns a :class:`ParsedCommand`.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from hinst.tasks.graph import TaskGraph

_TOKEN_RE = re.compile(r"[a-z0-9]+(?:'[a-z]+)?|[,;.!?]")
SEPARATORS = frozenset({",", ";", ".", "!", "?", "and", "then", "also", "after", "afterwards"})

CONTRACTIONS: dict[str, tuple[str, ...]] = {
    "i'd": ("i", "would"),
    "i'm": ("i", "am"),
    "i'll": ("i", "will"),
    "i've": ("i", "have"),
    "you'd": ("you", "would"),
    "you're": ("you", "are"),
    "you'll": ("you", "will"),
    "we'd": ("we", "would"),
    "we're": ("we", "are"),
    "it's": ("it", "is"),
    "that's": ("that", "is"),
    "what's": ("what", "is"),
    "where's": ("where", "is"),
    "there's": ("there", "is"),
    "let's": ("let", "us"),
    "can't": ("can", "not"),
    "won't": ("will", "not"),
    "don't": ("do", "not"),
    "doesn't": ("does", "not"),
    "didn't": ("did", "not"),
    "isn't": ("is", "not"),
    "wouldn't": ("would", "not"),
    "couldn't": ("could", "not"),
}

#: Polite or filler phrasings removed before matching (after contraction expansion).
POLITE_PHRASES: tuple[tuple[str, ...], ...] = tuple(
    tuple(p.split())
    for p in sorted(
        [
            "could you please",
            "could you kindly",
            "could you",
            "can you please",
            "can you",
            "would you please",
            "would you kindly",
            "would you mind",
            "would you be so kind as to",
            "would you",
            "will you please",
            "will you",
            "do you mind",
            "please",
            "pls",
            "kindly",
            "i would like you to",
            "i would like to",
            "i would like",
            "i would love",
            "i would",
            "i want you to",
            "i want to",
            "i want",
            "i need you to",
            "i need",
            "i wish",
            "may i have",
            "can i have",
            "could i have",
            "could i get",
            "can i get",
            "i will have",
            "go ahead and",
            "do me a favour and",
            "do me a favor and",
            "help me",
            "for me",
            "thank you",
            "thanks",
            "if you can",
            "if possible",
            "when you can",
            "right now",
            "hey robot",
        ],
        key=lambda p: -len(p.split()),
    )
)

STOPWORDS = frozenset(
    """a an the some any this that these those it them me my mine us our ours you your i we he she
    him her they their to for of in into on onto from with at by or not no now just be am do have
    can could would will may shall should let there here too as so right away up down out off over
    all every each everything something anything object thing item stuff piece slice bit couple
    pair few more again quickly soon today time hi hello hey robot hinst ok okay good nice new
    little also then and after afterwards what where who how which while very really""".split()
)

NUMBERS: dict[str, int] = {
    "a": 1,
    "an": 1,
    "one": 1,
    "two": 2,
    "three": 3,
    "four": 4,
    "five": 5,
    "six": 6,
    "seven": 7,
    "eight": 8,
    "nine": 9,
    "ten": 10,
    "couple": 2,
    "both": 2,
}
MAX_COUNT = 10

IRREGULAR: dict[str, str] = {
    "brought": "bring",
    "took": "take",
    "taken": "take",
    "gave": "give",
    "given": "give",
    "got": "get",
    "gotten": "get",
    "made": "make",
    "went": "go",
    "gone": "go",
    "goes": "go",
    "came": "come",
    "found": "find",
    "held": "hold",
    "left": "leave",
    "ate": "eat",
    "eaten": "eat",
    "sat": "sit",
    "bought": "buy",
    "saw": "see",
    "seen": "see",
    "laid": "lay",
    "fed": "feed",
    "knives": "knife",
    "loaves": "loaf",
    "shelves": "shelf",
    "halves": "half",
    "leaves": "leaf",
    "men": "man",
    "women": "woman",
    "children": "child",
    "people": "person",
    "teeth": "tooth",
    "feet": "foot",
    "mice": "mouse",
    "is": "be",
    "are": "be",
    "was": "be",
    "were": "be",
    "been": "be",
    "being": "be",
    "am": "be",
    "has": "have",
    "had": "have",
    "does": "do",
    "did": "do",
    "done": "do",
}

#: Words that look inflected but are not (never strip them).
KEEP = frozenset(
    """this his hers its yes us plus bus gas tongs scissors pliers tweezers clothes news always
    perhaps towards afterwards less please thanks series species lens chaos cactus status
    morning evening nothing something anything everything during ceiling pudding icing thing
    king ring sing string spring bring wing sling swing sibling darling need feed speed seed
    breed bed red shred hundred sacred bread""".split()
)

#: Base forms the lemmatizer may pick when rules are ambiguous (added to the graph's words).
BASE_VOCABULARY = frozenset(
    """bring serve pour hand give get take put place pick move carry make fetch tidy clean sort
    find locate approach come go deliver hold grab lift drop fill set leave arrange organize
    clear store pass lay eat drink open close wash cook prepare use stack""".split()
)

_VOWELS = "aeiou"


def _cv_pattern(word: str) -> str:
    out = []
    for i, ch in enumerate(word):
        vowel = ch in _VOWELS or (ch == "y" and i > 0 and word[i - 1] not in _VOWELS)
        out.append("v" if vowel else "c")
    return "".join(out)


def _measure(stem: str) -> int:
    collapsed = re.sub(r"(.)\1+", r"\1", _cv_pattern(stem))
    return collapsed.count("vc")


def _has_vowel(stem: str) -> bool:
    return "v" in _cv_pattern(stem)


def _restore_stem(stem: str) -> str:
    """After removing ``-ing``/``-ed``: undouble (putt -> put) or restore an ``e`` (serv)."""
    if len(stem) >= 3 and stem[-1] == stem[-2] and stem[-1] not in "lsz" + _VOWELS:
        return stem[:-1]
    if stem.endswith(("v", "z")) and not stem.endswith("zz"):
        return stem + "e"
    pattern = _cv_pattern(stem)
    if _measure(stem) == 1 and pattern.endswith("cvc") and stem[-1] not in "wxy":
        return stem + "e"
    if stem.endswith(("dg", "rc", "nc", "rg")):
        return stem + "e"
    return stem


def _candidates(word: str) -> list[str]:
    """Possible lemmas of ``word`` by suffix rule, the default (rule-based) one first."""
    w = word
    if w in IRREGULAR:
        return [IRREGULAR[w]]
    if w in KEEP or len(w) <= 3 or not w.isalpha():
        return [w]
    if w.endswith("ing") and len(w) > 4 and _has_vowel(w[:-3]):
        stem = w[:-3]
        return list(dict.fromkeys([_restore_stem(stem), stem, stem + "e", w]))
    if w.endswith("ied") and len(w) > 4:
        return [w[:-3] + "y", w]
    if w.endswith("ed") and len(w) > 3 and not w.endswith("eed") and _has_vowel(w[:-2]):
        stem = w[:-2]
        return list(dict.fromkeys([_restore_stem(stem), stem, stem + "e", w[:-1], w]))
    if w.endswith("ies") and len(w) > 4:
        return [w[:-3] + "y", w[:-1], w]
    if w.endswith(("sses", "shes", "ches", "xes", "zzes")):
        return [w[:-2], w[:-1], w]
    if w.endswith("oes"):
        first = [w[:-2], w[:-1]] if len(w) > 5 else [w[:-1], w[:-2]]
        return [*first, w]
    if w.endswith("s") and not w.endswith(("ss", "us", "is", "ous")):
        return [w[:-1], w]
    return [w]


def lemmatize(word: str, vocabulary: Iterable[str] | None = None) -> str:
    """The lemma of one lowercase word: plural -> singular, verb form -> base form.

    Rules first; when a ``vocabulary`` is given (the graph's words) and the rule's answer is not
    in it, the first other candidate that is wins (``serving`` -> ``serve``, ``located`` ->
    ``locate``).
    """
    candidates = _candidates(word)
    if vocabulary is None:
        return candidates[0]
    vocab = vocabulary if isinstance(vocabulary, (set, frozenset)) else set(vocabulary)
    for cand in candidates:
        if cand in vocab:
            return cand
    return candidates[0]


def tokenize(text: str) -> list[str]:
    """Lowercase words, numbers and the punctuation marks that separate clauses."""
    text = text.lower().replace("\u2019", "'").replace("\u2018", "'").replace("`", "'")
    tokens: list[str] = []
    for tok in _TOKEN_RE.findall(text):
        if tok in CONTRACTIONS:
            tokens.extend(CONTRACTIONS[tok])
        elif tok.endswith("'s"):
            tokens.append(tok[:-2])
        elif "'" in tok:
            tokens.append(tok.replace("'", ""))
        else:
            tokens.append(tok)
    return tokens


def strip_polite(tokens: list[str]) -> tuple[list[str], list[str]]:
    """Remove polite phrasings anywhere; return the remaining tokens and what was removed."""
    out: list[str] = []
    removed: list[str] = []
    i = 0
    while i < len(tokens):
        for phrase in POLITE_PHRASES:
            n = len(phrase)
            if tuple(tokens[i : i + n]) == phrase:
                removed.append(" ".join(phrase))
                i += n
                break
        else:
            out.append(tokens[i])
            i += 1
    return out, removed


def phrase_key(text: str, vocabulary: Iterable[str] | None = None) -> tuple[str, ...]:
    """The lemma sequence of a name or alias (underscores are spaces): its lexicon key."""
    words = [t for t in tokenize(text.replace("_", " ")) if t not in SEPARATORS or t == "and"]
    return tuple(lemmatize(w, vocabulary) for w in words if w not in ",;.!?")


@dataclass(frozen=True)
class Segment:
    """One clause of a command: a task (None if no verb was found) and its objects in order.

    ``objects`` repeats an object as often as the command counts it ("two eggs").
    """

    task: str | None
    objects: tuple[str, ...] = ()
    verb: str | None = None


@dataclass(frozen=True)
class ParsedCommand:
    """What :func:`parse` understood of a command."""

    text: str
    verbs: tuple[str, ...]
    tasks: tuple[str, ...]
    objects: tuple[str, ...]
    unknown_words: tuple[str, ...]
    counts: Mapping[str, int] = field(default_factory=dict)
    segments: tuple[Segment, ...] = ()
    lemmas: tuple[str, ...] = ()
    polite: tuple[str, ...] = ()

    @property
    def understood(self) -> bool:
        """True if at least one task or object was recognised."""
        return bool(self.tasks or self.objects)


@dataclass
class _Seg:
    task: str | None = None
    verb: str | None = None
    objects: list[str] = field(default_factory=list)
    closed: bool = False  # a separator came after the last match


def parse(text: str, graph: TaskGraph) -> ParsedCommand:
    """Parse ``text`` against the graph's task and object names and aliases."""
    tokens, polite = strip_polite(tokenize(text))
    vocab = graph.vocabulary()
    lemmas = [t if t in ",;.!?" else lemmatize(t, vocab) for t in tokens]
    lexicon = graph.lexicon()
    longest = max((len(k) for k in lexicon), default=1)

    verbs: list[str] = []
    unknown: list[str] = []
    segments: list[_Seg] = []
    pending = 0
    i = 0
    while i < len(lemmas):
        match = None
        for n in range(min(longest, len(lemmas) - i), 0, -1):
            entry = lexicon.get(tuple(lemmas[i : i + n]))
            if entry is not None:
                match = (n, entry)
                break
        if match is None:
            lemma = lemmas[i]
            if lemma.isdigit():
                pending = min(int(lemma), MAX_COUNT)
            elif lemma in NUMBERS:
                pending = NUMBERS[lemma]
            elif lemma in SEPARATORS:
                if segments:
                    segments[-1].closed = True
            elif lemma not in STOPWORDS and tokens[i] not in STOPWORDS:
                unknown.append(tokens[i])
            i += 1
            continue
        n, (kind, name) = match
        phrase = " ".join(tokens[i : i + n])
        i += n
        if kind == "task":
            verbs.append(phrase)
            current = segments[-1] if segments else None
            if current is None:
                segments.append(_Seg(task=name, verb=phrase))
            elif current.task == name:
                current.closed = False
            elif current.task is None:
                current.task, current.verb, current.closed = name, phrase, False
            elif not current.objects and not current.closed:
                # "bring me breakfast": the later, more specific phrase names the task
                current.task, current.verb = name, phrase
            else:
                segments.append(_Seg(task=name, verb=phrase))
            pending = 0
        else:
            if not segments:
                segments.append(_Seg())
            segments[-1].objects.extend([name] * max(pending, 1))
            pending = 0

    counts: dict[str, int] = {}
    for seg in segments:
        for obj in seg.objects:
            counts[obj] = counts.get(obj, 0) + 1
    tasks = tuple(dict.fromkeys(s.task for s in segments if s.task is not None))
    return ParsedCommand(
        text=text,
        verbs=tuple(verbs),
        tasks=tasks,
        objects=tuple(counts),
        unknown_words=tuple(unknown),
        counts=counts,
        segments=tuple(Segment(s.task, tuple(s.objects), s.verb) for s in segments),
        lemmas=tuple(lemmas),
        polite=tuple(polite),
    )
