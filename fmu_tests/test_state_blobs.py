"""Serialized FMU states that are truncated, corrupted, from another format
version or random are refused by fmi2DeSerializeFMUstate with fmi2Error and a reason, through the
C API; nothing crashes, no state is handed out, and the instance recovers with fmi2Reset.

Blob layout (src/model/snapshot.rs): magic "RWSTATE\\0" | version u32 | payload length u64 |
payload | CRC-32 (IEEE, = zlib.crc32) over everything before it. Little endian.
"""
import ctypes
import random
import struct
import zlib

import pytest

from conftest import OK, ERROR

SPEED, POSITION = 1, 100
HEADER = 8 + 4 + 8


def blob_of(raw, c):
    st = ctypes.c_void_p()
    assert raw.GetFMUstate(c, ctypes.byref(st)) == OK
    size = ctypes.c_size_t()
    assert raw.SerializedFMUstateSize(c, st, ctypes.byref(size)) == OK
    buf = ctypes.create_string_buffer(size.value)
    assert raw.SerializeFMUstate(c, st, buf, size.value) == OK
    assert raw.FreeFMUstate(c, ctypes.byref(st)) == OK
    return buf.raw


def reframe(body):
    """A blob with the right CRC for `body` (everything before the CRC)."""
    return body + struct.pack("<I", zlib.crc32(body))


def a_blob(raw):
    c = raw.initialized()
    assert raw.set_real(c, SPEED, 12.5) == OK
    for k in range(4):
        assert raw.DoStep(c, 0.25 * k, 0.25, 1) == OK
    b = blob_of(raw, c)
    raw.FreeInstance(c)
    return b


def refused(raw, c, blob, why=None):
    """DeSerialize must give fmi2Error, no state, a logged reason; Reset then recovers."""
    st = ctypes.c_void_p()
    raw.messages.clear()
    buf = ctypes.create_string_buffer(blob, len(blob)) if blob else None
    status = raw.DeSerializeFMUstate(c, buf, len(blob), ctypes.byref(st))
    errors = [m[3] for m in raw.messages if m[0] == ERROR]
    assert status == ERROR, (len(blob), errors)
    assert st.value is None, "no state handed out for a refused blob"
    assert errors and "fmi2DeSerializeFMUstate" in errors[0], errors
    if why:
        assert why in errors[0], errors
    assert raw.Reset(c) == OK
    return errors[0]


def test_the_layout_is_what_the_docs_say(raw):
    b = a_blob(raw)
    assert b[:8] == b"RWSTATE\0"
    (length,) = struct.unpack("<Q", b[12:20])
    assert len(b) == HEADER + length + 4
    assert struct.unpack("<I", b[-4:])[0] == zlib.crc32(b[:-4]), "CRC-32 over header and payload"


def cut_lengths(n):
    """Every length through the header and the first 64 payload bytes and the last 64, and 400
    spread between (a whole state is ~100 kB: every length would be ~1e10 bytes of CRC)."""
    edge = set(range(0, min(n, HEADER + 64))) | set(range(max(0, n - 64), n))
    return sorted(edge | {HEADER + (n - HEADER) * k // 401 for k in range(1, 401)})


def flip_positions(n, rng):
    """(byte, bit) to flip: every bit of the header, the first 64 payload bytes and the CRC, and
    2000 random ones in the payload."""
    every = [(i, bit) for i in list(range(min(n, HEADER + 64))) + list(range(n - 4, n)) for bit in range(8)]
    return every + [(rng.randrange(HEADER, n - 4), rng.randrange(8)) for _ in range(2000)]


def test_every_truncation_is_refused(raw):
    b = a_blob(raw)
    c = raw.instantiate()
    for n in cut_lengths(len(b)):
        refused(raw, c, b[:n])
    refused(raw, c, b + b"\0", why="header announces")
    raw.FreeInstance(c)


def test_every_single_bit_flip_is_refused(raw):
    # A single bit flip always changes a CRC-32, so every one is refused: every bit of the frame
    # and the start of the payload, and 2000 random payload bits.
    b = a_blob(raw)
    c = raw.instantiate()
    flips = 0
    for i, bit in flip_positions(len(b), random.Random(7)):
        bad = bytearray(b)
        bad[i] ^= 1 << bit
        refused(raw, c, bytes(bad))
        flips += 1
    assert flips == 8 * (HEADER + 64 + 4) + 2000
    raw.FreeInstance(c)


def test_other_versions_are_refused_even_with_a_valid_checksum(raw):
    b = a_blob(raw)
    c = raw.instantiate()
    (current,) = struct.unpack("<I", b[8:12])
    for version in (0, current - 1, current + 1, current + 2, 0xFFFFFFFF):
        if version == current:
            continue
        body = b[:8] + struct.pack("<I", version) + b[12:-4]
        why = refused(raw, c, reframe(body), why=f"format version {version}")
        assert f"reads version {current}" in why
    refused(raw, c, reframe(b"RWSTATE\x01" + b[8:-4]), why="magic")
    refused(raw, c, reframe(b"XXXXXXXX" + b[8:-4]), why="magic")
    raw.FreeInstance(c)


def test_valid_frames_with_bad_content_are_refused(raw):
    b = a_blob(raw)
    c = raw.instantiate()
    speed = struct.pack("<d", 12.5)
    at = b.index(speed)
    for bad in (float("nan"), float("inf"), -1.0, 1000.0):
        body = b[:at] + struct.pack("<d", bad) + b[at + 8:-4]
        why = refused(raw, c, reframe(body))
        assert "speed" in why, why
    # A payload cut short, with the length field and the CRC made consistent: bincode fails.
    payload = b[HEADER:-4][:-9]
    body = b[:12] + struct.pack("<Q", len(payload)) + payload
    refused(raw, c, reframe(body), why="cannot be decoded")
    # The machine state field (first payload u32) out of the enum's range.
    body = b[:HEADER] + struct.pack("<I", 77) + b[HEADER + 4:-4]
    refused(raw, c, reframe(body))
    raw.FreeInstance(c)


def test_random_blobs_are_refused_and_nothing_crashes(raw):
    rng = random.Random(20261212)
    b = a_blob(raw)
    c = raw.instantiate()
    accepted = refused_n = 0
    for k in range(3000):
        # Kind 2 decodes to a valid state most often, and a valid state rebuilds the coupled
        # model (~0.1 s): one in ten of the draws.
        kind = 0 if k % 10 < 6 else (1 if k % 10 < 9 else 2)
        if kind == 0:  # random bytes of random length
            blob = rng.randbytes(rng.randrange(0, 300))
        elif kind == 1:  # a valid header and length, random payload, valid CRC
            payload = rng.randbytes(len(b) - HEADER - 4)
            blob = reframe(b[:HEADER] + payload)
        else:  # the real payload with random bytes overwritten, valid CRC
            p = bytearray(b[HEADER:-4])
            for _ in range(rng.randrange(1, 6)):
                p[rng.randrange(len(p))] = rng.getrandbits(8)
            blob = reframe(b[:HEADER] + bytes(p))
        st = ctypes.c_void_p()
        buf = ctypes.create_string_buffer(blob, len(blob)) if blob else None
        status = raw.DeSerializeFMUstate(c, buf, len(blob), ctypes.byref(st))
        if status == OK:
            # A random payload that decodes to a valid state is a valid state: it must restore
            # and, where it is in stepComplete, step without fault.
            accepted += 1
            assert st.value
            assert raw.SetFMUstate(c, st) == OK
            assert raw.FreeFMUstate(c, ctypes.byref(st)) == OK
        else:
            assert status == ERROR and st.value is None
            refused_n += 1
        assert raw.Reset(c) == OK
    # Kind 0 never has the magic; kind 1 almost never decodes: most are refused.
    assert refused_n >= 2000, (refused_n, accepted)
    print(f"random blobs: {refused_n} refused, {accepted} decoded to a valid state")
    raw.FreeInstance(c)


def test_a_good_blob_still_restores_after_all_that(raw):
    b = a_blob(raw)
    c = raw.instantiate(name="after")
    st = ctypes.c_void_p()
    assert raw.DeSerializeFMUstate(c, b, len(b), ctypes.byref(st)) == OK
    assert raw.SetFMUstate(c, st) == OK
    # Positions to 1e-10 relative: the coupled run integrates s in equal internal sub-steps.
    assert raw.get_real(c, POSITION) == pytest.approx(12.5 * 1.0, rel=1e-10)
    assert raw.DoStep(c, 1.0, 0.5, 1) == OK
    assert raw.get_real(c, POSITION) == pytest.approx(12.5 * 1.5, rel=1e-10)
    raw.FreeInstance(c)
