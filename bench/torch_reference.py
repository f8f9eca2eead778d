#!/usr/bin/python3
"""The JL2P network, the sequence model and the plan model's two networks in PyTorch, as a
cross-check of jl2p's hand-written layers, and the JL2P speed baseline of bench/RESULTS.md (run
it with Debian's /usr/bin/python3 and python3-torch).

  torch_reference.py check MODEL DUMP [--sensitivity]
      MODEL: a jl2p model file (JL2PMODL v1, or v2..v4 of kind "jl2p", "sequence" or "plan";
      a plan model must be v3 or v4 and its layout fields must record this script's clause factors,
      FACTOR_CLASSES: 28 actions, 9 directions, ..., 8 manners); DUMP: what
      `jl2p_model_reference_dump MODEL DUMP` wrote (JL2PTREF v1: the batch plus jl2p's z,
      decoder outputs, loss and gradients, in double and in float; for the sequence model also
      the duration head u; for the plan model its parser's and its decoder's, each on a batch
      of its own). Loads the weights into torch.nn modules and runs the same batch in float64:
        JL2P: nn.Embedding, a multi-layer nn.LSTM over pack_padded_sequence, nn.GRU,
          nn.GRUCell, nn.Linear; both paths (sentence and pose encoder), Smooth L1 summed.
        sequence: nn.Embedding, nn.LSTM over pack_padded_sequence returning every word's
          top-layer output, nn.Linear duration head, nn.GRUCell over [x_t; c_t; tau(t+1)],
          nn.Linear query and output layer; the scaled dot-product attention over each
          sentence's own words, the 19 time features tau and the loss (Smooth L1 of frames
          1..T summed plus the dump's duration weight * (u - ln(D / 5 s))^2 per sample)
          written here in torch.
        plan, path "parser" (model::CommandParser): nn.Embedding, a bidirectional nn.LSTM over
          pack_padded_sequence (jl2p's "parser.forward.*" and "parser.backward.*"), five
          nn.Linear (query, slot, heads, pointer, none); the three slots' scaled attention,
          the tanh slot vectors, the seven heads' softmax, the count and duration pointers over
          {none} and the number tokens and the loss (each trained head's cross-entropy, each
          pointer's -log of its right answers' total probability) written here in torch.
          Compared: s, every slot's attention, the heads' logits and probabilities, the
          pointers' probabilities, the loss and every parser gradient.
        plan, path "decoder" (model::PlanDecoder): nn.GRUCell over [x_t; u_{t+1}] from h_0 = 0
          (u = the plan's conditions of each frame, 143 per frame), nn.Linear, the residual;
          Smooth L1 of frames 1..T summed. Compared: the outputs of training's decode and of
          generation's generate, the loss and every decoder gradient.
      Compares per tensor e = ||jl2p - torch||_2 / ||torch||_2 (Frobenius norm of the whole
      tensor; a tensor whose torch value is all zeros must be all zeros in jl2p).
      Tolerances, for jl2p double and jl2p float (2 threads) alike: z, u, outputs, the parser's
      values and loss 1e-4, gradients 1e-3 (the issue's figures; measured for JL2P and the
      sequence model: ~1e-15 in double, ~1e-6 in float; JL2P at hidden 8..1024, the sequence
      model at hidden 8..192, T 1..32; the plan model, 2026-12-22, shipped file, batch 16, T 32:
      worst 1.3e-15 (parser) and 4.2e-15 (decoder) in double, 4.5e-7 and 2.0e-6 in float; fresh
      models at decoder hidden 8..256, parser 3..96 per direction, batch 1..6, T 1..32 alike).
      Prints a table, exits 1 on any disagreement, 2 on bad input.
      --sensitivity: afterwards plants bugs in torch and requires each to make its quantity
      FAIL the check (by default the decoder outputs of every path), so a passing check is
      known to be able to fail: the first two gate blocks of every recurrent layer swapped
      (LSTM i/f, GRU r/z: a gate-order bug); for the sequence model also the attention without
      its 1/sqrt(H) scale and the time features of frame t instead of t+1 (off by one); for the
      plan model, one network at a time: the parser LSTM's i/f gates (its logits must fail),
      the parser's attention without its 1/sqrt(2H) scale (logits), pointers over every word
      instead of the number tokens only (pointer probabilities), the decoder GRU's r/z gates
      and the decoder reading the conditions of frame t instead of t+1 (outputs).

  torch_reference.py speed --out TORCH.json
      PyTorch float32 training samples/s (Adam + gradient clipping, encoder path alternating
      like the coin flip) at hidden 1024 / batch 100 / T 16 and hidden 256 / batch 64 / T 32 on
      2 threads, and the time to generate 50 frames from one 9-word sentence on 1 thread at
      hidden 256 and 1024 (embedding 300, window 16) and at the shipped config (hidden 192,
      embedding 128, window 32). The same workloads as bench/model_bench.cpp.

  torch_reference.py compare TORCH.json JL2P.json
      The side-by-side table with the ratios (JL2P.json: Google Benchmark's --benchmark_out).
"""

import argparse
import json
import math
import os
import struct
import sys
import time
import zlib

import numpy as np
import torch
from torch import nn
from torch.nn.utils.rnn import pack_padded_sequence, pad_packed_sequence, pad_sequence

FEATURES = 68
HEADER = struct.Struct("<8sIQI")  # magic, version, payload size, CRC-32 of the payload


class InputFileError(Exception):
    """A file that is not what it should be (exit code 2)."""


class Payload:
    """Little-endian reader of a jl2p binary container (jl2p/util/binary_file.hpp)."""

    def __init__(self, path, magic, max_version):
        self.path = path
        try:
            with open(path, "rb") as f:
                data = f.read()
        except OSError as e:
            raise InputFileError(f"{path}: {e.strerror}") from e
        if len(data) < HEADER.size:
            raise InputFileError(f"{path}: shorter than the {HEADER.size}-byte header")
        file_magic, version, size, crc = HEADER.unpack_from(data)
        if file_magic != magic:
            raise InputFileError(f"{path}: magic is {file_magic!r}, expected {magic!r}")
        if version > max_version:
            raise InputFileError(f"{path}: version {version} is newer than {max_version}")
        self.version = version
        self.data = data[HEADER.size:]
        if len(self.data) != size:
            raise InputFileError(f"{path}: payload is {len(self.data)} bytes, header says {size}")
        if zlib.crc32(self.data) != crc:
            raise InputFileError(f"{path}: checksum mismatch (corrupted file)")
        self.offset = 0

    def take(self, count, field):
        if self.offset + count > len(self.data):
            raise InputFileError(f"{self.path}: truncated at {field}")
        chunk = self.data[self.offset:self.offset + count]
        self.offset += count
        return chunk

    def get(self, fmt, field):
        s = struct.Struct("<" + fmt)
        return s.unpack(self.take(s.size, field))[0]

    def get_string(self, field):
        return self.take(self.get("Q", field), field).decode("utf-8")

    def get_array(self, dtype, field):
        count = self.get("Q", field)
        dtype = np.dtype(dtype).newbyteorder("<")
        return np.frombuffer(self.take(count * dtype.itemsize, field), dtype=dtype).copy()

    def get_named_matrices(self, dtype, kind):
        """u64 count, then per matrix: name, u64 rows, u64 cols, array (column-major), as
        {name: (rows x cols) array}: the weights section (nn/parameter_io.hpp) and the dump."""
        matrices = {}
        for _ in range(self.get("Q", kind + " count")):
            name = self.get_string(kind + " name")
            rows, cols = self.get("Q", name + " rows"), self.get("Q", name + " cols")
            values = self.get_array(dtype, name + " values")
            if values.size != rows * cols:
                raise InputFileError(f"{self.path}: {kind} {name} has {values.size} values for "
                                     f"{rows} x {cols}")
            matrices[name] = column_major(values, rows, cols)
        return matrices

    def expect_end(self):
        if self.offset != len(self.data):
            raise InputFileError(f"{self.path}: {len(self.data) - self.offset} unread bytes")


def column_major(values, rows, cols):
    """jl2p stores a (rows x cols) tensor column-major: the row-major (cols x rows) transpose."""
    return values.reshape(cols, rows).T


MODEL_KINDS = ("jl2p", "sequence", "plan")
MODEL_FILE_VERSION = 4  # jl2p/model/model_file.hpp's kModelFileVersion
# The clause factors (jl2p/model/clause_factors.hpp) and their class counts: action, direction,
# speed, side, rotation, angle, manner. A plan model file records them (version 3 on).
FACTOR_CLASSES = (28, 9, 4, 4, 3, 4, 8)
FACTOR_NAMES = ("actions", "directions", "speeds", "sides", "rotations", "angles", "manners")
PLAN_TABLES = 3 * 3  # PlanTables: per relation (3) and back-off level (3) a table of lines
# A table line: an i32 key per factor, f64 intercept, f64 slope, u64 samples, f64 median count.
PLAN_LINE_BYTES = len(FACTOR_CLASSES) * 4 + 4 * 8


def check_plan_layout(p):
    """A plan model's recorded clause factors must be this script's (InputFileError naming the
    first that differs); a version 2 plan model (14 actions, no manner) has none recorded."""
    if p.version < 3:
        raise InputFileError(f"{p.path}: a plan model of format version {p.version} (14 actions, "
                             "6 directions, no manner): retrain it")
    factors = p.get("I", "clause factor count")
    if factors != len(FACTOR_CLASSES):
        raise InputFileError(f"{p.path}: a plan model of {factors} clause factors, this script "
                             f"knows {len(FACTOR_CLASSES)}")
    for name, expected in zip(FACTOR_NAMES, FACTOR_CLASSES):
        recorded = p.get("I", "clause factor classes")
        if recorded != expected:
            theirs = f"{recorded} {name}" if recorded > 1 else f"no {name[:-1]}"
            raise InputFileError(f"{p.path}: a plan model of {theirs}; this script knows "
                                 f"{expected} {name}: retrain it")
    if p.version >= 4:
        # The version of the decoder's conditions it was trained with, skipped: the dump holds
        # the conditions jl2p gave each frame, which the decoder is checked on.
        p.get("I", "decoder conditions version")


def read_plan_section(p, config):
    """The plan section of a plan model file into config (the parser's sizes), after checking
    its clause factors; skips the decoder conditions' version (format 4 on), the low start poses (a u32 count, then per pose a u32 posture and
    an f32 array of 68 values), the refusal, the action keys and the plan tables. Returns the
    parser's weights."""
    check_plan_layout(p)
    for _ in range(p.get("I", "low start pose count")):
        p.get("I", "start posture")
        p.get_array("f4", "low start pose")
    config["parser_embedding_dim"] = p.get("Q", "parser embedding")
    config["parser_hidden_size"] = p.get("Q", "parser hidden size")
    config["parser_slot_size"] = p.get("Q", "parser slot size")
    p.get("d", "refusal confidence")
    for _ in range(p.get("Q", "action key count")):
        p.get_string("action key")
    for _ in range(3):
        p.get("d", "plan idle")
    for _ in range(PLAN_TABLES):
        for _ in range(p.get("Q", "plan table size")):
            p.take(PLAN_LINE_BYTES, "plan line")
    return p.get_named_matrices("f4", "parser tensor")


def read_model(path):
    """The config and weights of a jl2p model file (layout: jl2p/model/model_file.hpp; a
    version 1 file has no kind and is JL2P). Returns (config dict with "kind", {tensor name:
    float32 (rows x cols) array in jl2p's orientation}); a plan model's weights are the
    decoder's ("plan.*") and the parser's ("parser.*") together."""
    p = Payload(path, b"JL2PMODL", MODEL_FILE_VERSION)
    kind = p.get_string("model kind") if p.version >= 2 else "jl2p"
    if kind not in MODEL_KINDS:
        raise InputFileError(f"{path}: model kind '{kind}' is unknown (expected jl2p, sequence "
                             "or plan)")
    config = {
        "kind": kind,
        "vocabulary_size": p.get("Q", "vocabulary size"),
        "embedding_dim": p.get("Q", "embedding dimension"),
        "hidden_size": p.get("Q", "hidden size"),
        "sentence_layers": p.get("I", "sentence encoder layers"),
        "feature_dim": p.get("Q", "feature dimension"),
        "train_embedding": p.get("B", "train embedding flag") != 0,
        "fps": p.get("d", "fps"),
        "window": p.get("Q", "window length"),
        "facing_sigma_frames": p.get("d", "facing sigma"),
    }
    if kind == "sequence":
        config["min_duration_s"] = p.get("d", "shortest duration")
        config["max_duration_s"] = p.get("d", "longest duration")
    p.get_array("f4", "start pose")
    for _ in range(p.get("Q", "vocabulary size")):
        p.get_string("vocabulary word")
    p.get("I", "normaliser dimension")
    p.get_array("f8", "normaliser mean")
    p.get_array("f8", "normaliser variance")
    p.get_string("training description")
    parser_weights = read_plan_section(p, config) if kind == "plan" else {}
    weights = p.get_named_matrices("f4", "tensor")
    p.expect_end()
    if set(weights) & set(parser_weights):
        raise InputFileError(f"{path}: a tensor name is both the parser's and the decoder's")
    weights.update(parser_weights)
    if config["feature_dim"] != FEATURES:
        raise InputFileError(f"{path}: feature dimension {config['feature_dim']}, expected 68")
    return config, weights


def read_dump(path):
    """{record name: float64 (rows x cols) array} of a jl2p_model_reference_dump file."""
    p = Payload(path, b"JL2PTREF", 1)
    records = p.get_named_matrices("f8", "record")
    p.expect_end()
    return records


class SentenceEncoder(nn.Module):
    """pe: embedding -> multi-layer LSTM over the packed sentences -> top layer's last state."""

    def __init__(self, vocabulary, embedding_dim, hidden, layers):
        super().__init__()
        self.embedding = nn.Embedding(vocabulary, embedding_dim)
        self.lstm = nn.LSTM(embedding_dim, hidden, num_layers=layers)

    def encode(self, sentences):
        """sentences: list of 1-D LongTensors (token ids). Returns (words, lengths, z): the top
        layer's output at every word (max words x batch x hidden, zero past a sentence's end),
        the sentence lengths (batch) and z (batch x hidden), all in the original batch order."""
        lengths = torch.tensor([len(s) for s in sentences])
        padded = pad_sequence(sentences)  # (max words, batch)
        packed = pack_padded_sequence(self.embedding(padded), lengths, enforce_sorted=False)
        outputs, (h_n, _) = self.lstm(packed)
        words, _ = pad_packed_sequence(outputs)
        return words, lengths, h_n[-1]

    def forward(self, sentences):
        """Returns z (batch x hidden)."""
        return self.encode(sentences)[2]


class PoseEncoder(nn.Module):
    """qe: GRU over the window, z = its state after the last frame."""

    def __init__(self, features, hidden):
        super().__init__()
        self.gru = nn.GRU(features, hidden)

    def forward(self, poses):
        """poses: (steps, batch, features). Returns z (batch x hidden)."""
        _, h_n = self.gru(poses)
        return h_n[0]


class PoseDecoder(nn.Module):
    """qd: h_0 = z, x_0 = first frame; h_t = cell(x_{t-1}, h_{t-1}), y_t = x_{t-1} + out(h_t),
    x_t = y_t (no teacher forcing)."""

    def __init__(self, features, hidden):
        super().__init__()
        self.cell = nn.GRUCell(features, hidden)
        self.out = nn.Linear(hidden, features)

    def forward(self, z, first_frame, steps):
        """Returns y_1..y_steps as (steps, batch, features)."""
        h, x = z, first_frame
        outputs = []
        for _ in range(steps):
            h = self.cell(x, h)
            x = x + self.out(h)
            outputs.append(x)
        return torch.stack(outputs)


class Jl2p(nn.Module):
    """Parameter names equal jl2p's tensor names ("pe.lstm.weight_ih_l0", "qd.cell.bias_hh")."""

    PATHS = ("sentence", "pose")

    def __init__(self, vocabulary, embedding_dim, hidden, layers=2, features=FEATURES):
        super().__init__()
        self.pe = SentenceEncoder(vocabulary, embedding_dim, hidden, layers)
        self.qe = PoseEncoder(features, hidden)
        self.qd = PoseDecoder(features, hidden)

    def batch_loss(self, sentences, poses, path):
        """jl2p's model::batch_loss: z from `path` ("sentence" or "pose"), decode steps frames
        from each window's first frame, Smooth L1 (beta 1) summed over every element of
        y_1..y_T against frames 0..T-1. Returns (z, outputs, loss)."""
        z = self.pe(sentences) if path == "sentence" else self.qe(poses)
        outputs = self.qd(z, poses[0], poses.shape[0])
        loss = nn.functional.smooth_l1_loss(outputs, poses, reduction="sum", beta=1.0)
        return z, outputs, loss

    def checked_values(self, batch, path):
        """{record suffix: torch tensor} of the dump's quantities other than the gradients."""
        z, outputs, loss = self.batch_loss(batch.sentences, batch.poses, path)
        return {"z": z, "outputs": outputs, "loss": loss}


TIME_FEATURES = 19
DURATION_REFERENCE_S = 5.0  # the duration head's unit: u = ln(D / 5 s)
PROGRESS_HARMONICS = 4
TIME_PERIODS_S = (0.5, 1.0, 2.0, 4.0)


def time_features(frame, fps, durations):
    """tau(frame) of jl2p's model::time_features for every sample (durations: batch, seconds;
    returns batch x 19): progress s / D clamped at 2, ln(D / 5 s), whether s is past D, sin and
    cos of pi j min(progress, 1) for j = 1..4, sin and cos of 2 pi s / P for the four periods."""
    s = frame / fps
    progress = s / durations
    done = torch.clamp(progress, max=1.0)
    columns = [torch.clamp(progress, max=2.0), torch.log(durations / DURATION_REFERENCE_S),
               (progress >= 1.0).to(durations.dtype)]
    for j in range(1, PROGRESS_HARMONICS + 1):
        columns += [torch.sin(math.pi * j * done), torch.cos(math.pi * j * done)]
    for period in TIME_PERIODS_S:
        angle = torch.full_like(durations, 2 * math.pi * s / period)
        columns += [torch.sin(angle), torch.cos(angle)]
    assert len(columns) == TIME_FEATURES
    return torch.stack(columns, dim=1)


class SequenceSentenceEncoder(SentenceEncoder):
    """The sequence model's pe: JL2P's sentence encoder plus the duration head u = Linear(z)."""

    def __init__(self, vocabulary, embedding_dim, hidden, layers):
        super().__init__(vocabulary, embedding_dim, hidden, layers)
        self.duration = nn.Linear(hidden, 1)


class SequenceDecoder(nn.Module):
    """The sequence model's qd: h_0 = z, x_0 = the first frame, c_0 = 0; for t = 0..steps-1
    h = cell([x_t; c_t; tau(t+1)], h), q = query(h), a = softmax over the sentence's own words
    of (e_w . q) / sqrt(H), c_{t+1} = sum_w a_w e_w, y_t = x_t + out([h; c_{t+1}]), x_{t+1} = y_t.
    attention_scale and time_offset are there for the planted bugs of --sensitivity."""

    def __init__(self, features, hidden):
        super().__init__()
        self.cell = nn.GRUCell(features + hidden + TIME_FEATURES, hidden)
        self.query = nn.Linear(hidden, hidden)
        self.out = nn.Linear(2 * hidden, features)
        self.attention_scale = 1.0 / math.sqrt(hidden)
        self.time_offset = 1  # step t is given tau(t + 1), the time of the frame it decodes

    def forward(self, z, words, lengths, first_frame, durations, fps, steps):
        """words: (max words, batch, hidden); returns y_0..y_{steps-1} (steps, batch, F)."""
        padding = torch.arange(words.shape[0])[:, None] >= lengths[None, :]  # (words, batch)
        h, x, c = z, first_frame, torch.zeros_like(z)
        outputs = []
        for t in range(steps):
            tau = time_features(t + self.time_offset, fps, durations)
            h = self.cell(torch.cat([x, c, tau], dim=1), h)
            scores = torch.einsum("wbh,bh->wb", words, self.query(h)) * self.attention_scale
            attention = torch.softmax(scores.masked_fill(padding, -math.inf), dim=0)
            c = torch.einsum("wb,wbh->bh", attention, words)
            x = x + self.out(torch.cat([h, c], dim=1))
            outputs.append(x)
        return torch.stack(outputs)


class SequenceModel(nn.Module):
    """jl2p's model::SequenceModel (sequence_model.hpp), parameters named like jl2p's tensors
    ("pe.duration.weight", "qd.cell.weight_ih", "qd.query.bias", "qd.out.weight")."""

    PATHS = ("sequence",)

    def __init__(self, vocabulary, embedding_dim, hidden, layers=2, features=FEATURES):
        super().__init__()
        self.pe = SequenceSentenceEncoder(vocabulary, embedding_dim, hidden, layers)
        self.qd = SequenceDecoder(features, hidden)

    def checked_values(self, batch, path):
        """model::sequence_batch_loss: decode frames 1..T from frame 0, Smooth L1 (beta 1)
        summed against them, plus duration_weight * (u - ln(D / 5 s))^2 summed over samples."""
        words, lengths, z = self.pe.encode(batch.sentences)
        duration = self.pe.duration(z)[:, 0]
        steps = batch.poses.shape[0] - 1
        outputs = self.qd(z, words, lengths, batch.poses[0], batch.durations, batch.fps, steps)
        pose_loss = nn.functional.smooth_l1_loss(outputs, batch.poses[1:], reduction="sum",
                                                 beta=1.0)
        duration_error = duration - torch.log(batch.durations / DURATION_REFERENCE_S)
        loss = pose_loss + batch.duration_weight * torch.sum(duration_error ** 2)
        return {"z": z, "duration": duration[:, None], "outputs": outputs, "loss": loss}


PARSER_SLOTS = 3
# The parser's heads, their logits stacked in this order: one per clause factor, a class per
# value, the action head with one more, "no clause": (29, 9, 4, 4, 3, 4, 8), 61 logits.
HEAD_CLASSES = (FACTOR_CLASSES[0] + 1,) + FACTOR_CLASSES[1:]
NO_CLAUSE = FACTOR_CLASSES[0]
# The decoder's conditions per frame (model::plan_conditions): per clause, the frame's and the
# next, a one-hot per factor plus count / 10 and "has a count" (62 rows each); then in a
# clause / in an idle (2), progress (4), count phase (4), phase (4), clause index (3), past the
# last clause (1), progress through the motion (1): 143 rows.
CLAUSE_FEATURES = sum(FACTOR_CLASSES) + 2
PLAN_CONDITIONS = 2 * CLAUSE_FEATURES + 2 + 4 + 4 + 4 + 3 + 1 + 1


class CommandParser(nn.Module):
    """jl2p's model::CommandParser (command_parser.hpp): embedding, a bidirectional nn.LSTM
    over the packed sentences (e_w = [f_w; b_w], s = [f_last; b_first], 2H each); per slot k
    q_k = query(s)_k, a_k = softmax over the sentence's words of (e_w . q_k) / sqrt(2H),
    c_k = sum_w a_kw e_w, g_k = tanh(slot([c_k; s; onehot(k)])), the heads' logits heads(g_k),
    and two pointers (count, duration) over {none} and the number tokens: score_w = e_w . U_p g_k
    (pointer(g_k), 2 x 2H), none = V_p g_k (none(g_k)). attention_scale and number_mask are
    there for the planted bugs of --sensitivity."""

    def __init__(self, vocabulary, embedding_dim, hidden, slot):
        super().__init__()
        width = 2 * hidden
        self.embedding = nn.Embedding(vocabulary, embedding_dim)
        self.lstm = nn.LSTM(embedding_dim, hidden, bidirectional=True)
        self.query = nn.Linear(width, PARSER_SLOTS * width)
        self.slot = nn.Linear(2 * width + PARSER_SLOTS, slot)
        self.heads = nn.Linear(slot, sum(HEAD_CLASSES))
        self.pointer = nn.Linear(slot, 2 * width)
        self.none = nn.Linear(slot, 2)
        self.attention_scale = 1.0 / math.sqrt(width)
        self.number_mask = True  # the pointers choose among the number tokens only

    def forward(self, sentences, values):
        """sentences: list of 1-D LongTensors (key ids); values: per sentence, each word's
        number value (NaN: no number). Returns s (batch x 2H) and per sample the attention
        (slots x words), the logits (slots x 60) and the pointers' log-probabilities (slots x 2 x
        (1 + words): none, then each word; -inf for a word that is no number)."""
        lengths = torch.tensor([len(s) for s in sentences])
        packed = pack_padded_sequence(self.embedding(pad_sequence(sentences)), lengths,
                                      enforce_sorted=False)
        outputs, (h_n, _) = self.lstm(packed)
        words, _ = pad_packed_sequence(outputs)  # (max words, batch, 2H): [f_w; b_w]
        sentence = torch.cat([h_n[0], h_n[1]], dim=1)  # forward after the last word, backward
        width = sentence.shape[1]                      # after the first
        queries = self.query(sentence).view(-1, PARSER_SLOTS, width)
        onehot = torch.eye(PARSER_SLOTS, dtype=sentence.dtype)
        attention, logits, pointers = [], [], []
        for b, n in enumerate(lengths.tolist()):
            e = words[:n, b]  # (words, 2H)
            a = torch.softmax(queries[b] @ e.T * self.attention_scale, dim=1)
            x = torch.cat([a @ e, sentence[b].expand(PARSER_SLOTS, width), onehot], dim=1)
            g = torch.tanh(self.slot(x))
            scores = torch.einsum("kpd,nd->kpn", self.pointer(g).view(PARSER_SLOTS, 2, width), e)
            scores = torch.cat([self.none(g)[:, :, None], scores], dim=2)
            valid = torch.cat([torch.tensor([True]), ~torch.isnan(values[b])])
            if not self.number_mask:
                valid = torch.ones_like(valid)
            attention.append(a)
            logits.append(self.heads(g))
            pointers.append(torch.log_softmax(scores.masked_fill(~valid, -math.inf), dim=2))
        return sentence, attention, logits, pointers


class PlanDecoder(nn.Module):
    """jl2p's model::PlanDecoder (plan_decoder.hpp): h_0 = 0, x_0 = the first frame; step t
    h = cell([x_t; u_{t+1}], h), y_t = x_t + out(h), x_{t+1} = y_t (no teacher forcing), u_f =
    the plan's conditions of frame f. condition_offset is there for a planted bug."""

    def __init__(self, features, hidden):
        super().__init__()
        self.cell = nn.GRUCell(features + PLAN_CONDITIONS, hidden)
        self.out = nn.Linear(hidden, features)
        self.condition_offset = 1  # step t decodes frame t + 1 and reads its conditions

    def forward(self, first_frame, conditions, steps):
        """conditions: (frames, batch, 143) of frames 0..steps; returns y_0..y_{steps-1}."""
        h = torch.zeros(first_frame.shape[0], self.cell.hidden_size, dtype=first_frame.dtype)
        x = first_frame
        outputs = []
        for t in range(steps):
            h = self.cell(torch.cat([x, conditions[t + self.condition_offset]], dim=1), h)
            x = x + self.out(h)
            outputs.append(x)
        return torch.stack(outputs)


class PlanModel(nn.Module):
    """The plan model's two networks, each with its own batch and path: "parser" (tensors
    "parser.*"; torch's bidirectional LSTM "parser.lstm.*[_reverse]" is jl2p's
    "parser.forward.*" and "parser.backward.*") and "decoder" (tensors "plan.*")."""

    PATHS = ("parser", "decoder")
    PATH_TENSORS = {"parser": "parser.", "decoder": "plan."}

    def __init__(self, keys, key_dim, parser_hidden, slot, hidden, features=FEATURES):
        super().__init__()
        self.parser = CommandParser(keys, key_dim, parser_hidden, slot)
        self.plan = PlanDecoder(features, hidden)

    @staticmethod
    def jl2p_name(name):
        if name.startswith("parser.lstm."):
            direction = "backward" if name.endswith("_reverse") else "forward"
            return f"parser.{direction}." + name[len("parser.lstm."):].removesuffix("_reverse")
        return name

    def parser_values(self, batch):
        """model::CommandParser::loss and ::predict: the sum over samples and slots of each
        trained head's cross-entropy and, in a slot with a clause, of each pointer's -log of
        the probability of its right answers together (none, or every token of the value)."""
        sentence, attention, logits, pointers = self.parser(batch.sentences, batch.values)
        size = len(batch.sentences)
        loss = torch.zeros((), dtype=sentence.dtype)
        probabilities = []
        bounds = [int(bound) for bound in np.cumsum((0,) + HEAD_CLASSES)]
        for b in range(size):
            heads = [torch.log_softmax(logits[b][:, lo:hi], dim=1)
                     for lo, hi in zip(bounds[:-1], bounds[1:])]
            probabilities.append(torch.exp(torch.cat(heads, dim=1)))
            for k in range(PARSER_SLOTS):
                classes = batch.classes[:, k * size + b]
                for head, wanted in zip(heads, classes):
                    if wanted >= 0:
                        loss = loss - head[k, int(wanted)]
                if classes[0] == NO_CLAUSE:
                    continue
                for p in range(2):
                    right = torch.from_numpy(batch.right[b][:, p * PARSER_SLOTS + k] > 0)
                    if not right.any():
                        raise InputFileError(f"batch.right.{b}: slot {k} has a clause but "
                                             f"pointer {p} no right answer")
                    loss = loss - torch.logsumexp(pointers[b][k, p][right], dim=0)
        values = {"sentence": sentence}
        for b in range(size):
            values[f"attention.{b}"] = attention[b]
        # Slot-major like jl2p's columns k*B + b.
        values["logits"] = torch.stack(logits, dim=1).reshape(PARSER_SLOTS * size, -1)
        values["probabilities"] = torch.stack(probabilities, dim=1).reshape(PARSER_SLOTS * size,
                                                                            -1)
        for b in range(size):
            values[f"pointer.{b}"] = torch.exp(pointers[b]).transpose(0, 1).reshape(
                2 * PARSER_SLOTS, -1)
        values["loss"] = loss
        return values

    def checked_values(self, batch, path):
        if path == "parser":
            return self.parser_values(batch)
        # model::plan_batch_loss: frames 1..T decoded from frame 0, Smooth L1 (beta 1) summed.
        steps = batch.poses.shape[0] - 1
        outputs = self.plan(batch.poses[0], batch.conditions, steps)
        loss = nn.functional.smooth_l1_loss(outputs, batch.poses[1:], reduction="sum", beta=1.0)
        # The dump's "generated" is jl2p's inference path (PlanDecoder::generate): the same frames.
        return {"outputs": outputs, "generated": outputs, "loss": loss}


MODEL_CLASSES = {"jl2p": Jl2p, "sequence": SequenceModel, "plan": PlanModel}


def jl2p_to_torch(name, matrix):
    """A jl2p (rows x cols) tensor as the torch parameter: biases are vectors, the embedding
    table is stored dim x vocabulary (torch: vocabulary x dim)."""
    if name.endswith(".embedding.weight"):
        return matrix.T
    if matrix.shape[1] == 1 and "bias" in name:
        return matrix[:, 0]
    return matrix


def jl2p_parameters(model, path=None):
    """{jl2p tensor name: torch parameter} of the model, or of one path's network (the plan
    model's paths have their own tensors; the other models' paths share them all)."""
    rename = getattr(model, "jl2p_name", lambda name: name)
    params = {rename(name): p for name, p in model.named_parameters()}
    prefix = getattr(model, "PATH_TENSORS", {}).get(path, "")
    return {name: p for name, p in params.items() if name.startswith(prefix)}


def model_from_file(config, weights, dtype):
    if config["kind"] == "plan":
        model = PlanModel(config["vocabulary_size"], config["parser_embedding_dim"],
                          config["parser_hidden_size"], config["parser_slot_size"],
                          config["hidden_size"], config["feature_dim"]).to(dtype)
    else:
        model = MODEL_CLASSES[config["kind"]](config["vocabulary_size"], config["embedding_dim"],
                                              config["hidden_size"], config["sentence_layers"],
                                              config["feature_dim"]).to(dtype)
    params = jl2p_parameters(model)
    if set(params) != set(weights):
        raise InputFileError("tensors differ from the torch model: only in the file "
                             f"{sorted(set(weights) - set(params))}, only in torch "
                             f"{sorted(set(params) - set(weights))}")
    with torch.no_grad():
        for name, p in params.items():
            value = torch.from_numpy(np.ascontiguousarray(jl2p_to_torch(name, weights[name])))
            if tuple(value.shape) != tuple(p.shape):
                raise InputFileError(f"tensor {name} is {tuple(value.shape)}, torch expects "
                                     f"{tuple(p.shape)}")
            p.copy_(value.to(dtype))
    if config["kind"] != "plan":  # the parser's key vectors are always trained
        model.pe.embedding.weight.requires_grad_(config["train_embedding"])
    return model


class Batch:
    """The dump's batch: sentences (list of LongTensors), poses (frames, batch, 68) float64;
    the sequence model's also durations (batch) in seconds, fps and the duration weight; the
    plan model's also per sentence its words' number values (float64 tensors, NaN: no number)
    and pointer targets (batch.right.<b>), the head classes (7 x slots*batch) and the
    conditions of frames 0..T (frames, batch, 143)."""

    def __init__(self, sentences, poses, durations=None, fps=None, duration_weight=None,
                 values=None, classes=None, right=None, conditions=None):
        self.sentences, self.poses = sentences, poses
        self.durations, self.fps, self.duration_weight = durations, fps, duration_weight
        self.values, self.classes, self.right = values, classes, right
        self.conditions = conditions


def dump_record(records, name):
    if name not in records:
        raise InputFileError(f"dump has no record {name}")
    return records[name]


def batch_from_dump(records, kind):
    """JL2P's batch has T frames per sample, the sequence model's T + 1 (the first is given)."""
    batch = int(dump_record(records, "batch.size")[0, 0])
    steps = int(dump_record(records, "batch.steps")[0, 0])
    sentences = [torch.from_numpy(dump_record(records, f"batch.sentence.{b}")[0].astype(np.int64))
                 for b in range(batch)]
    frames = steps + 1 if kind in ("sequence", "plan") else steps
    poses = dump_record(records, "batch.poses")  # 68 x frames*B, column t*B + b
    if poses.shape != (FEATURES, frames * batch):
        raise InputFileError(f"batch.poses is {poses.shape}, a {kind} model's batch of {batch} x "
                             f"T {steps} is {(FEATURES, frames * batch)} (dump of another kind?)")
    poses = torch.from_numpy(np.ascontiguousarray(poses.T.reshape(frames, batch, FEATURES)))
    if kind == "plan":
        return plan_batch_from_dump(records, sentences, poses)
    if kind != "sequence":
        return Batch(sentences, poses)
    durations = dump_record(records, "batch.durations")
    if durations.shape != (1, batch):
        raise InputFileError(f"batch.durations is {durations.shape}, expected {(1, batch)}")
    return Batch(sentences, poses, torch.from_numpy(durations[0].copy()),
                 float(dump_record(records, "batch.fps")[0, 0]),
                 float(dump_record(records, "batch.duration_weight")[0, 0]))


def plan_batch_from_dump(records, sentences, poses):
    """The plan model's batch: the parser's (values, classes, right answers) beside the
    decoder's conditions."""
    frames, batch = poses.shape[0], poses.shape[1]
    values, right = [], []
    for b, sentence in enumerate(sentences):
        words = len(sentence)
        v = dump_record(records, f"batch.values.{b}")
        r = dump_record(records, f"batch.right.{b}")
        if v.shape != (1, words) or r.shape != (1 + words, 2 * PARSER_SLOTS):
            raise InputFileError(f"batch.values.{b} is {v.shape} and batch.right.{b} "
                                 f"{r.shape} for {words} words")
        values.append(torch.from_numpy(v[0].copy()))
        right.append(r)
    classes = dump_record(records, "batch.classes")
    if classes.shape != (len(HEAD_CLASSES), PARSER_SLOTS * batch):
        raise InputFileError(f"batch.classes is {classes.shape}, expected "
                             f"{(len(HEAD_CLASSES), PARSER_SLOTS * batch)}")
    conditions = dump_record(records, "batch.conditions")  # 143 x frames*B, column t*B + b
    if conditions.shape != (PLAN_CONDITIONS, frames * batch):
        raise InputFileError(f"batch.conditions is {conditions.shape}, expected "
                             f"{(PLAN_CONDITIONS, frames * batch)}")
    conditions = torch.from_numpy(
        np.ascontiguousarray(conditions.T.reshape(frames, batch, PLAN_CONDITIONS)))
    return Batch(sentences, poses, values=values, classes=classes, right=right,
                 conditions=conditions)


def time_major_columns(outputs):
    """(steps, batch, F) -> jl2p's F x steps*batch layout."""
    steps, batch, features = outputs.shape
    return outputs.reshape(steps * batch, features).T


def relative_error(ours, reference):
    diff = np.linalg.norm(ours - reference)
    scale = np.linalg.norm(reference)
    if scale == 0.0:
        return 0.0 if diff == 0.0 else float("inf")
    return diff / scale


TOLERANCES = {  # precision -> (z/duration/outputs/loss, gradients)
    "double": (1e-4, 1e-3),
    "float": (1e-4, 1e-3),
}


def jl2p_layout(key, value):
    """A torch value of checked_values as the dump's record: z (batch x H) and u (batch x 1)
    one column per sample, outputs time-major, the loss 1 x 1; any other the transpose (the
    plan model's parser values come as rows of the dump's columns)."""
    value = value.detach()
    if key in ("outputs", "generated"):
        return time_major_columns(value).numpy()
    if key == "loss":
        return np.array([[value.item()]])
    return value.numpy().T


def torch_reference_values(model, batch, path):
    """{record suffix: float64 array in jl2p's layout} computed by torch."""
    model.zero_grad(set_to_none=True)
    checked = model.checked_values(batch, path)
    checked["loss"].backward()
    values = {key: jl2p_layout(key, value) for key, value in checked.items()}
    for name, p in jl2p_parameters(model, path).items():
        grad = p.grad if p.grad is not None else torch.zeros_like(p)
        grad = grad.detach().numpy()
        if name.endswith(".embedding.weight"):
            grad = grad.T
        elif grad.ndim == 1:
            grad = grad[:, None]
        values["grad." + name] = grad
    return values


def compare(records, references, print_table):
    """Rows (precision, path, quantity, error, tolerance, ok) for every record of both
    precisions, printed as a table if asked."""
    rows = []
    for precision, (tol_value, tol_grad) in TOLERANCES.items():
        for path, reference in references.items():
            for key, expected in reference.items():
                name = f"{precision}.{path}.{key}"
                ours = dump_record(records, name)
                if ours.shape != expected.shape:
                    raise InputFileError(f"record {name} is {ours.shape}, torch's {expected.shape}")
                tol = tol_grad if key.startswith("grad.") else tol_value
                error = relative_error(ours, expected)
                rows.append((precision, path, key, error, tol, error <= tol))
    if print_table:
        print(f"{'jl2p':<7} {'path':<9} {'quantity':<34} {'||jl2p-torch||/||torch||':>24} "
              f"{'tolerance':>9}")
        for precision, path, key, error, tol, ok in rows:
            print(f"{precision:<7} {path:<9} {key:<34} {error:>24.3e} {tol:>9.0e}"
                  f"{'' if ok else '  FAIL'}")
    return rows


def swap_gates(model, types=(nn.LSTM, nn.GRU, nn.GRUCell)):
    """The classic port bug: the first two gate blocks of every recurrent weight swapped (LSTM
    input/forget, GRU reset/update), of the modules of `types`."""
    with torch.no_grad():
        for module in model.modules():
            if not isinstance(module, types):
                continue
            hidden = module.hidden_size
            for p in module.parameters():
                first = p[:hidden].clone()
                p[:hidden] = p[hidden:2 * hidden]
                p[hidden:2 * hidden] = first


def drop_attention_scale(model):
    model.qd.attention_scale = 1.0


def time_features_off_by_one(model):
    model.qd.time_offset = 0


def drop_parser_attention_scale(model):
    model.parser.attention_scale = 1.0


def pointers_over_every_word(model):
    model.parser.number_mask = False


def conditions_off_by_one(model):
    model.plan.condition_offset = 0


# kind -> [(description, function planting the bug in a fresh copy of the torch model, {path:
# quantity that must FAIL} or None: every path's decoder outputs)]; a quantity "q" also stands
# for the per-sample records "q.<b>", any of which failing detects the bug.
PLANTED_BUGS = {
    "jl2p": [("swapped gates (LSTM i/f, GRU r/z)", swap_gates, None)],
    "sequence": [("swapped gates (LSTM i/f, GRU r/z)", swap_gates, None),
                 ("attention without its 1/sqrt(H) scale", drop_attention_scale, None),
                 ("time features of frame t instead of t+1", time_features_off_by_one, None)],
    "plan": [("parser LSTM gates swapped (i/f, both directions)",
              lambda model: swap_gates(model.parser, (nn.LSTM,)), {"parser": "logits"}),
             ("parser attention without its 1/sqrt(2H) scale", drop_parser_attention_scale,
              {"parser": "logits"}),
             ("parser pointers over every word, not the number tokens only",
              pointers_over_every_word, {"parser": "pointer"}),
             ("decoder GRU gates swapped (r/z)",
              lambda model: swap_gates(model.plan, (nn.GRUCell,)), {"decoder": "outputs"}),
             ("decoder conditions of frame t instead of t+1", conditions_off_by_one,
              {"decoder": "outputs"})],
}


def reference_values(model, batch):
    return {path: torch_reference_values(model, batch, path) for path in model.PATHS}


def check_sensitivity(config, weights, records, batch):
    """Every planted bug must make its quantity FAIL on each of its paths (by default the
    decoder outputs of every path). Returns the number of bugs the check missed."""
    missed_bugs = 0
    for description, plant, required in PLANTED_BUGS[config["kind"]]:
        model = model_from_file(config, weights, torch.float64)
        plant(model)
        rows = compare(records, reference_values(model, batch), print_table=False)
        required = required or {path: "outputs" for path in model.PATHS}
        missed = [path for path, quantity in required.items()
                  if all(ok for _, p, key, _, _, ok in rows
                         if p == path and (key == quantity or key.startswith(quantity + ".")))]
        if missed:
            print(f"torch_reference: sensitivity FAILED: {description} not detected on {missed}")
            missed_bugs += 1
        else:
            print(f"torch_reference: sensitivity ok: {description}: the check fails "
                  f"({sum(not r[-1] for r in rows)} quantities disagree)")
    return missed_bugs


def run_check(args):
    torch.set_num_threads(max(1, min(2, os.cpu_count() or 1)))
    config, weights = read_model(args.model)
    records = read_dump(args.dump)
    batch = batch_from_dump(records, config["kind"])
    model = model_from_file(config, weights, torch.float64)
    references = reference_values(model, batch)
    steps = batch.poses.shape[0] - (0 if config["kind"] == "jl2p" else 1)
    if config["kind"] == "plan":
        network = (f"parser: keys {config['vocabulary_size']}, key vectors "
                   f"{config['parser_embedding_dim']}, LSTM {config['parser_hidden_size']} per "
                   f"direction, slot {config['parser_slot_size']}; decoder hidden "
                   f"{config['hidden_size']}")
    else:
        network = (f"vocabulary {config['vocabulary_size']}, embedding {config['embedding_dim']}, "
                   f"hidden {config['hidden_size']}, {config['sentence_layers']} LSTM layers")
    print(f"model {args.model}: kind {config['kind']}, {network}; batch {batch.poses.shape[1]} x "
          f"T {steps}; torch {torch.__version__} float64")
    failures = sum(not row[-1] for row in compare(records, references, print_table=True))
    if failures:
        print(f"torch_reference: {failures} quantities disagree with PyTorch")
        return 1
    print("torch_reference: jl2p agrees with PyTorch (double and float)")
    if args.sensitivity and check_sensitivity(config, weights, records, batch):
        return 1
    return 0


# ---------------------------------------------------------------------------------------------
# Speed

VOCABULARY = 2000
EMBEDDING = 300


def random_sentences(generator, count, min_words, max_words):
    lengths = torch.randint(min_words, max_words + 1, (count,), generator=generator)
    return [torch.randint(0, VOCABULARY, (int(n),), generator=generator) for n in lengths]


def measure_training(hidden, batch, steps, threads, min_seconds):
    """Samples/s of Algorithm 1's step: loss of one path, backward, clip to norm 5, Adam."""
    torch.set_num_threads(threads)
    torch.manual_seed(1)
    generator = torch.Generator().manual_seed(2)
    model = Jl2p(VOCABULARY, EMBEDDING, hidden)
    optimiser = torch.optim.Adam(model.parameters(), lr=1e-3)
    sentences = random_sentences(generator, batch, 5, 15)
    poses = torch.rand((steps, batch, FEATURES), generator=generator) * 2 - 1

    def step(iteration):
        path = "sentence" if iteration % 2 == 0 else "pose"
        optimiser.zero_grad(set_to_none=True)
        _, _, loss = model.batch_loss(sentences, poses, path)
        loss.backward()
        nn.utils.clip_grad_norm_(model.parameters(), 5.0)
        optimiser.step()

    for i in range(2):  # warm-up: allocations, both paths
        step(i)
    iterations, start = 0, time.perf_counter()
    while iterations < 4 or time.perf_counter() - start < min_seconds:
        step(iterations)
        iterations += 1
    elapsed = time.perf_counter() - start
    return {"hidden": hidden, "batch": batch, "T": steps, "threads": threads,
            "iterations": iterations, "samples_per_s": batch * iterations / elapsed}


def measure_generation(hidden, embedding, frames, window, min_seconds):
    """Median wall-clock and CPU ms to generate `frames` frames from one 9-word sentence on one
    thread, as model::generate does: z = pe(sentence), windows of `window` frames restarting
    from z. CPU time is the figure that survives a loaded machine."""
    torch.set_num_threads(1)
    torch.manual_seed(3)
    generator = torch.Generator().manual_seed(4)
    model = Jl2p(VOCABULARY, embedding, hidden).eval()
    sentence = random_sentences(generator, 1, 9, 9)
    first = torch.zeros((1, FEATURES))

    def generate():
        with torch.no_grad():
            z = model.pe(sentence)
            x, h = first, z
            out = torch.empty((frames, FEATURES))
            for frame in range(frames):
                if frame % window == 0:
                    h = z
                h = model.qd.cell(x, h)
                x = x + model.qd.out(h)
                out[frame] = x[0]
            return out

    for _ in range(3):
        generate()
    times, cpu_times, start = [], [], time.perf_counter()
    while len(times) < 10 or time.perf_counter() - start < min_seconds:
        t0, c0 = time.perf_counter(), time.process_time()
        generate()
        times.append(time.perf_counter() - t0)
        cpu_times.append(time.process_time() - c0)
    return {"hidden": hidden, "embedding": embedding, "frames": frames, "window": window,
            "repetitions": len(times), "ms": 1e3 * float(np.median(times)),
            "cpu_ms": 1e3 * float(np.median(cpu_times))}


def loaded_blas():
    """Shared libraries of a BLAS mapped into this process (after a matmul)."""
    torch.ones(64, 64) @ torch.ones(64, 64)
    try:
        with open("/proc/self/maps") as maps:
            libs = {line.split()[-1] for line in maps if "blas" in line.lower()}
    except OSError:
        return []
    return sorted(libs)


def run_speed(args):
    result = {
        "torch": torch.__version__,
        "blas": loaded_blas(),
        "openblas_env": {k: os.environ[k] for k in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE",
                                                    "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS")
                         if k in os.environ},
        "training": [measure_training(h, b, t, 2, args.min_seconds)
                     for h, b, t in ((1024, 100, 16), (256, 64, 32))],
        "generation": [measure_generation(h, e, 50, w, args.min_seconds / 2)
                       for h, e, w in ((256, EMBEDDING, 16), (1024, EMBEDDING, 16),
                                       (192, 128, 32))],
    }
    with open(args.out, "w") as f:
        json.dump(result, f, indent=1)
    print(f"torch {result['torch']}, BLAS {', '.join(result['blas']) or 'none found'}")
    return 0


def google_benchmark_runs(path):
    with open(path) as f:
        report = json.load(f)
    runs = {}
    for b in report["benchmarks"]:
        if b.get("run_type", "iteration") == "iteration":
            runs[b["name"]] = b
    return report.get("context", {}), runs


def run_compare(args):
    with open(args.torch_json) as f:
        ours = json.load(f)
    context, runs = google_benchmark_runs(args.jl2p_json)
    print(f"PyTorch {ours['torch']} (BLAS: {', '.join(ours['blas']) or 'none found'}; "
          f"OpenBLAS variables set: {ours['openblas_env'] or 'none'}) vs jl2p "
          f"({context.get('num_cpus', '?')} CPUs, load {context.get('load_avg', '?')})")
    print(f"{'training, float32, 2 threads':<44} {'torch samples/s':>15} {'jl2p samples/s':>15} "
          f"{'jl2p/torch':>10}")
    status = 0
    for t in ours["training"]:
        name = (f"BM_TrainingStep/hidden:{t['hidden']}/batch:{t['batch']}/T:{t['T']}/"
                f"threads:{t['threads']}/real_time")
        if name not in runs:
            print(f"missing jl2p benchmark {name}")
            status = 1
            continue
        jl2p_rate = runs[name]["items_per_second"]
        print(f"{'hidden ' + str(t['hidden']) + ', batch ' + str(t['batch']) + ', T ' + str(t['T']):<44} "
              f"{t['samples_per_s']:>15.1f} {jl2p_rate:>15.1f} {jl2p_rate / t['samples_per_s']:>9.2f}x")
    print(f"{'generating 50 frames, 1 thread':<44} {'torch ms':>15} {'jl2p ms':>15} "
          f"{'torch/jl2p':>10} {'torch CPU ms':>13} {'jl2p CPU ms':>12} {'torch/jl2p':>10}")
    for g in ours["generation"]:
        if g["embedding"] == EMBEDDING:
            name = f"BM_Generate/hidden:{g['hidden']}/frames:{g['frames']}/window:{g['window']}"
        else:
            name = (f"BM_GenerateShippedConfig/hidden:{g['hidden']}/embedding:{g['embedding']}/"
                    f"frames:{g['frames']}/window:{g['window']}")
        if name not in runs:
            print(f"missing jl2p benchmark {name}")
            status = 1
            continue
        run = runs[name]
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[run.get("time_unit", "ns")]
        jl2p_ms, jl2p_cpu_ms = run["real_time"] * scale, run["cpu_time"] * scale
        label = f"hidden {g['hidden']}, embedding {g['embedding']}, window {g['window']}"
        print(f"{label:<44} {g['ms']:>15.3f} {jl2p_ms:>15.3f} {g['ms'] / jl2p_ms:>9.2f}x "
              f"{g['cpu_ms']:>13.3f} {jl2p_cpu_ms:>12.3f} {g['cpu_ms'] / jl2p_cpu_ms:>9.2f}x")
    return status


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    check = sub.add_parser("check", help="compare a jl2p dump with PyTorch")
    check.add_argument("model")
    check.add_argument("dump")
    check.add_argument("--sensitivity", action="store_true",
                       help="also require planted bugs (swapped gates, ...) to be detected")
    speed = sub.add_parser("speed", help="PyTorch training and generation speed")
    speed.add_argument("--out", required=True)
    speed.add_argument("--min-seconds", type=float, default=6.0,
                       help="measuring time per training configuration")
    comp = sub.add_parser("compare", help="side-by-side table with Google Benchmark's JSON")
    comp.add_argument("torch_json")
    comp.add_argument("jl2p_json")
    args = parser.parse_args()
    try:
        return {"check": run_check, "speed": run_speed, "compare": run_compare}[args.command](args)
    except InputFileError as e:
        print(f"torch_reference: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
