"""Rebuild a rosbag2 bag's metadata.yaml from its storage files (the role of ``ros2 bag reindex``).

A recorder killed with SIGKILL leaves its storage file but no metadata.yaml; an .mcap then also
lacks its summary section and footer, and may end in a record cut off half way.

* ``.mcap``: the records are scanned from the start (chunks decompressed, messages counted per
  channel). A partial record at the end is dropped; a last chunk whose message indexes were cut
  off gets them written again; then what the writer's close() would have written is appended
  (the rosbag2 metadata record, data end, summary: schemas, channels, chunk indexes,
  statistics, summary offsets, footer), so that indexed readers (rosbags, Foxglove) open the
  file. A file that already ends in a valid footer is read and never changed. A complete record
  that does not decode (not what a killed writer leaves) is an error and nothing is changed.
* ``.db3``: opened read-write, which rolls back the transaction a killed writer left open (its
  hot journal); topics, counts and times come from the tables.

metadata.yaml is then written as rosbags' ``Writer.close()`` writes it (version 9). ROS-free.

    reindex(path, force=False) -> ReindexResult   # BagError when the bag cannot be read
"""

from __future__ import annotations

import os
import sqlite3
import sys
import zlib
from dataclasses import dataclass, field
from io import BytesIO, StringIO
from pathlib import Path
from typing import Any, BinaryIO

from sesn.atomic import atomic_write_text
from sesn.ros_bag import BagError

MCAP_MAGIC = b"\x89MCAP0\r\n"
OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE = 0x01, 0x02, 0x03, 0x04, 0x05
OP_CHUNK, OP_MESSAGE_INDEX, OP_CHUNK_INDEX, OP_ATTACHMENT = 0x06, 0x07, 0x08, 0x09
OP_STATISTICS, OP_METADATA, OP_METADATA_INDEX = 0x0B, 0x0C, 0x0D
OP_SUMMARY_OFFSET, OP_DATA_END = 0x0E, 0x0F
# Records that a writer puts down only when it closes: the data written before them is the bag.
CLOSING_OPS = {OP_FOOTER, OP_CHUNK_INDEX, 0x0A, OP_STATISTICS, OP_METADATA, OP_METADATA_INDEX,
               OP_SUMMARY_OFFSET, OP_DATA_END}
NO_MESSAGE_START = 2**63 - 1  # rosbags' start time of a bag without messages
RECORD_HEAD = 9  # opcode (1) + length (8)
FOOTER_SIZE = RECORD_HEAD + 20 + len(MCAP_MAGIC)


class CorruptRecord(ValueError):
    """A record whose content does not parse."""


class _Cursor:
    """Little-endian MCAP primitives read from a bytes buffer."""

    def __init__(self, data: bytes) -> None:
        self.data = data
        self.pos = 0

    def take(self, n: int) -> bytes:
        if n < 0 or self.pos + n > len(self.data):
            raise CorruptRecord(f"field of {n} bytes runs past its record")
        chunk = self.data[self.pos:self.pos + n]
        self.pos += n
        return chunk

    def u16(self) -> int:
        return int.from_bytes(self.take(2), "little")

    def u32(self) -> int:
        return int.from_bytes(self.take(4), "little")

    def u64(self) -> int:
        return int.from_bytes(self.take(8), "little")

    def string(self) -> str:
        try:
            return self.take(self.u32()).decode()
        except UnicodeDecodeError as exc:
            raise CorruptRecord(f"string is not UTF-8 ({exc})") from exc

    def string_map(self) -> dict[str, str]:
        inner = _Cursor(self.take(self.u32()))
        found = {}
        while inner.pos < len(inner.data):
            key = inner.string()
            found[key] = inner.string()
        return found


def _u16(v: int) -> bytes:
    return v.to_bytes(2, "little")


def _u32(v: int) -> bytes:
    return v.to_bytes(4, "little")


def _u64(v: int) -> bytes:
    return v.to_bytes(8, "little")


def _string(s: str) -> bytes:
    data = s.encode()
    return _u32(len(data)) + data


def _record(op: int, content: bytes) -> bytes:
    return bytes([op]) + _u64(len(content)) + content


@dataclass
class McapSchema:
    id: int
    name: str
    encoding: str
    data: bytes


@dataclass
class McapChannel:
    id: int
    schema_id: int
    topic: str
    message_encoding: str
    metadata: dict[str, str]


@dataclass
class McapChunk:
    """A chunk record of the data section and the message index records after it."""

    offset: int
    length: int  # the whole record, opcode and length included
    start_time: int
    end_time: int
    compression: str
    compressed_size: int
    uncompressed_size: int
    counts: dict[int, int]
    index_offsets: dict[int, int] = field(default_factory=dict)
    index_end: int = 0
    # (log time, offset in the uncompressed chunk) per channel, to write lost message indexes
    entries: dict[int, list[tuple[int, int]]] = field(default_factory=dict)

    @property
    def end(self) -> int:
        return self.offset + self.length

    @property
    def indexed(self) -> bool:
        return set(self.index_offsets) >= set(self.counts)


@dataclass
class McapScan:
    """What the data section of an .mcap holds, and where the readable part ends."""

    path: Path
    size: int
    schemas: dict[int, McapSchema] = field(default_factory=dict)
    channels: dict[int, McapChannel] = field(default_factory=dict)
    chunks: list[McapChunk] = field(default_factory=list)
    counts: dict[int, int] = field(default_factory=dict)
    start_time: int = NO_MESSAGE_START
    end_time: int = 0
    data_end: int = 0
    """Offset just after the last complete data record (where a repair writes on)."""
    has_footer: bool = False
    torn_bytes: int = 0
    """Bytes of a record cut off at the end of the file (dropped by a repair)."""

    @property
    def message_count(self) -> int:
        return sum(self.counts.values())

    def add_message(self, channel_id: int, log_time: int) -> None:
        self.counts[channel_id] = self.counts.get(channel_id, 0) + 1
        self.start_time = min(self.start_time, log_time)
        self.end_time = max(self.end_time, log_time)


def _decompress(data: bytes, compression: str) -> bytes:
    if compression == "":
        return data
    if compression == "zstd":
        if sys.version_info >= (3, 14):
            from compression import zstd
        else:
            from backports import zstd  # rosbags' dependency before Python 3.14
        return bytes(zstd.decompress(data))
    if compression == "lz4":
        import lz4.frame  # rosbags' optional dependency

        return lz4.frame.decompress(data)
    raise CorruptRecord(f"unsupported chunk compression '{compression}'")


def _parse_schema(content: bytes) -> McapSchema:
    c = _Cursor(content)
    return McapSchema(c.u16(), c.string(), c.string(), c.take(c.u32()))


def _parse_channel(content: bytes) -> McapChannel:
    c = _Cursor(content)
    return McapChannel(c.u16(), c.u16(), c.string(), c.string(), c.string_map())


def _scan_chunk(scan: McapScan, offset: int, content: bytes) -> McapChunk:
    c = _Cursor(content)
    start_time, end_time, uncompressed_size, crc = c.u64(), c.u64(), c.u64(), c.u32()
    compression = c.string()
    compressed_size = c.u64()
    data = _decompress(c.take(compressed_size), compression)
    if len(data) != uncompressed_size:
        raise CorruptRecord(f"chunk holds {len(data)} bytes, its header says {uncompressed_size}")
    if crc and zlib.crc32(data) != crc:
        raise CorruptRecord("chunk CRC mismatch")
    chunk = McapChunk(offset, RECORD_HEAD + len(content), start_time, end_time, compression,
                      compressed_size, uncompressed_size, {})
    inner = _Cursor(data)
    while inner.pos < len(data):
        record_offset = inner.pos
        op = inner.take(1)[0]
        body = inner.take(inner.u64())
        if op == OP_SCHEMA:
            schema = _parse_schema(body)
            scan.schemas[schema.id] = schema
        elif op == OP_CHANNEL:
            channel = _parse_channel(body)
            scan.channels[channel.id] = channel
        elif op == OP_MESSAGE:
            m = _Cursor(body)
            channel_id, _sequence, log_time = m.u16(), m.u32(), m.u64()
            scan.add_message(channel_id, log_time)
            chunk.counts[channel_id] = chunk.counts.get(channel_id, 0) + 1
            chunk.entries.setdefault(channel_id, []).append((log_time, record_offset))
    return chunk


def _read_record(bio: BinaryIO, offset: int, size: int) -> tuple[int, bytes] | None:
    """(opcode, content) of the record at ``offset``; None when it runs past the end."""
    if offset + RECORD_HEAD > size:
        return None
    bio.seek(offset)
    head = bio.read(RECORD_HEAD)
    length = int.from_bytes(head[1:], "little")
    if offset + RECORD_HEAD + length > size:
        return None
    return head[0], bio.read(length)


def _has_footer(bio: BinaryIO, size: int) -> bool:
    if size < len(MCAP_MAGIC) * 2 + FOOTER_SIZE:
        return False
    bio.seek(size - FOOTER_SIZE)
    tail = bio.read(FOOTER_SIZE)
    return tail.endswith(MCAP_MAGIC) and tail[:RECORD_HEAD] == _record(OP_FOOTER, bytes(20))[:9]


def scan_mcap(path: str | Path) -> McapScan:
    """Scan an .mcap's data section; CorruptRecord or OSError when it cannot be read."""
    path = Path(path)
    size = path.stat().st_size
    scan = McapScan(path, size)
    with path.open("rb") as bio:
        if bio.read(len(MCAP_MAGIC)) != MCAP_MAGIC:
            raise CorruptRecord("not an MCAP file (bad magic)" if size else "empty file")
        scan.has_footer = _has_footer(bio, size)
        offset = len(MCAP_MAGIC)
        header = _read_record(bio, offset, size)
        if header is None or header[0] != OP_HEADER:
            raise CorruptRecord("no MCAP header record")
        if _Cursor(header[1]).string() != "ros2":
            raise CorruptRecord("the MCAP profile is not ros2")
        offset += RECORD_HEAD + len(header[1])
        scan.data_end = offset
        last_chunk: McapChunk | None = None
        while True:
            record = _read_record(bio, offset, size)
            if record is None:
                scan.torn_bytes = size - offset if not scan.has_footer else 0
                break
            op, content = record
            if op in CLOSING_OPS:
                break
            try:
                if op == OP_CHUNK:
                    if last_chunk is not None:
                        last_chunk.entries = {}  # only the last chunk may need its indexes again
                    last_chunk = _scan_chunk(scan, offset, content)
                    scan.chunks.append(last_chunk)
                elif op == OP_MESSAGE_INDEX:
                    if last_chunk is not None:
                        channel_id = _Cursor(content).u16()
                        last_chunk.index_offsets[channel_id] = offset
                        last_chunk.index_end = offset + RECORD_HEAD + len(content)
                elif op == OP_SCHEMA:
                    schema = _parse_schema(content)
                    scan.schemas[schema.id] = schema
                elif op == OP_CHANNEL:
                    channel = _parse_channel(content)
                    scan.channels[channel.id] = channel
                elif op == OP_MESSAGE:
                    m = _Cursor(content)
                    channel_id, _sequence, log_time = m.u16(), m.u32(), m.u64()
                    scan.add_message(channel_id, log_time)
            except CorruptRecord as exc:
                raise CorruptRecord(f"record 0x{op:02x} at offset {offset}: {exc}") from exc
            offset += RECORD_HEAD + len(content)
            scan.data_end = offset
        if last_chunk is not None and not last_chunk.indexed and not scan.has_footer:
            # killed while the message indexes of the last chunk were written: write them again
            scan.data_end = last_chunk.end
            scan.torn_bytes = size - scan.data_end
            last_chunk.index_offsets, last_chunk.index_end = {}, 0
    return scan


def _message_indexes(chunk: McapChunk, at: int) -> bytes:
    """The message index records of ``chunk`` written at offset ``at`` (fills index_offsets)."""
    out = BytesIO()
    for channel_id, entries in chunk.entries.items():
        chunk.index_offsets[channel_id] = at + out.tell()
        body = b"".join(_u64(t) + _u64(o) for t, o in entries)
        out.write(_record(OP_MESSAGE_INDEX, _u16(channel_id) + _u32(len(body)) + body))
    chunk.index_end = at + out.tell()
    return out.getvalue()


def _summary(scan: McapScan, summary_start: int, metadata_offset: int,
             metadata_length: int) -> bytes:
    """Summary section and footer (as rosbags' McapWriter.close lays them out)."""
    out = BytesIO()

    def group(op: int, records: list[bytes], offsets: list[bytes]) -> None:
        start = summary_start + out.tell()
        for rec in records:
            out.write(rec)
        if records:
            offsets.append(_record(OP_SUMMARY_OFFSET, bytes([op]) + _u64(start)
                                   + _u64(summary_start + out.tell() - start)))

    offsets: list[bytes] = []
    group(OP_SCHEMA, [_record(OP_SCHEMA, _u16(s.id) + _string(s.name) + _string(s.encoding)
                              + _u32(len(s.data)) + s.data)
                      for s in scan.schemas.values()], offsets)
    group(OP_CHANNEL, [_record(OP_CHANNEL, _u16(c.id) + _u16(c.schema_id) + _string(c.topic)
                               + _string(c.message_encoding) + _string_map(c.metadata))
                       for c in scan.channels.values()], offsets)
    group(OP_CHUNK_INDEX, [_chunk_index(chunk) for chunk in scan.chunks], offsets)
    group(OP_METADATA_INDEX, [_record(OP_METADATA_INDEX, _u64(metadata_offset)
                                      + _u64(metadata_length) + _string("rosbag2"))], offsets)
    counts = b"".join(_u16(cid) + _u64(n) for cid, n in sorted(scan.counts.items()))
    group(OP_STATISTICS, [_record(OP_STATISTICS, _u64(scan.message_count)
                                  + _u16(len(scan.schemas)) + _u32(len(scan.channels))
                                  + _u32(0) + _u32(1) + _u32(len(scan.chunks))
                                  + _u64(scan.start_time) + _u64(scan.end_time)
                                  + _u32(len(counts)) + counts)], offsets)
    summary_offset_start = summary_start + out.tell()
    for rec in offsets:
        out.write(rec)
    out.write(_record(OP_FOOTER, _u64(summary_start) + _u64(summary_offset_start) + _u32(0)))
    out.write(MCAP_MAGIC)
    return out.getvalue()


def _string_map(values: dict[str, str]) -> bytes:
    body = b"".join(_string(k) + _string(v) for k, v in values.items())
    return _u32(len(body)) + body


def _chunk_index(chunk: McapChunk) -> bytes:
    offsets = b"".join(_u16(cid) + _u64(off) for cid, off in chunk.index_offsets.items())
    index_length = chunk.index_end - chunk.end if chunk.index_offsets else 0
    return _record(OP_CHUNK_INDEX, _u64(chunk.start_time) + _u64(chunk.end_time)
                   + _u64(chunk.offset) + _u64(chunk.length) + _u32(len(offsets)) + offsets
                   + _u64(index_length) + _string(chunk.compression)
                   + _u64(chunk.compressed_size) + _u64(chunk.uncompressed_size))


def repair_mcap(scan: McapScan, serialized_metadata: str) -> None:
    """Cut the torn tail, rewrite lost message indexes and append data end, summary, footer."""
    with scan.path.open("r+b") as bio:
        bio.truncate(scan.data_end)
        bio.seek(scan.data_end)
        last = scan.chunks[-1] if scan.chunks else None
        if last is not None and not last.index_offsets and last.counts:
            bio.write(_message_indexes(last, scan.data_end))
        metadata_offset = bio.tell()
        sub = _string("serialized_metadata") + _string(serialized_metadata)
        metadata = _record(OP_METADATA, _string("rosbag2") + _u32(len(sub)) + sub)
        bio.write(metadata)
        bio.write(_record(OP_DATA_END, _u32(0)))
        bio.write(_summary(scan, bio.tell(), metadata_offset, len(metadata)))
        bio.flush()
        os.fsync(bio.fileno())


# -- metadata.yaml ---------------------------------------------------------------------------------
@dataclass
class TopicInfo:
    name: str
    type: str
    serialization_format: str
    offered_qos_profiles: list[dict[str, Any]]
    type_description_hash: str
    count: int = 0


@dataclass
class FileInfo:
    name: str
    start_time: int
    end_time: int
    count: int


@dataclass
class ReindexResult:
    path: Path
    storage: str
    topics: list[TopicInfo]
    files: list[FileInfo]
    repaired: list[str] = field(default_factory=list)
    """Storage files that were changed (torn tail dropped, summary and footer written)."""
    dropped_bytes: int = 0

    @property
    def message_count(self) -> int:
        return sum(t.count for t in self.topics)


def _qos_v9(value: str) -> list[dict[str, Any]]:
    """offered_qos_profiles as metadata.yaml version 9 writes them, from a stored string."""
    from rosbags.rosbag2.metadata import dump_qos_v9, parse_qos

    return [dict(q) for q in dump_qos_v9(parse_qos(value))] if value.strip() else []


def _type_hash(name: str, encoding: str, definition: str) -> str:
    """RIHS01 hash of a type from its embedded definition ('' if it cannot be computed)."""
    if encoding != "ros2msg":
        return ""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    try:
        store = get_typestore(Stores.EMPTY)
        store.register(get_types_from_msg(definition, name))
        return str(store.hash_rihs01(name))
    except Exception:  # a definition rosbags cannot parse: the hash is optional metadata
        return ""


def metadata_dict(result: ReindexResult) -> dict[str, Any]:
    """The ``rosbag2_bagfile_information`` of rosbags' Writer.close() (version 9)."""
    starts = [f.start_time for f in result.files if f.count]
    ends = [f.end_time for f in result.files if f.count]
    start = min(starts) if starts else NO_MESSAGE_START
    duration = max(0, (max(ends) if ends else 0) - start)
    return {
        "version": 9,
        "storage_identifier": result.storage,
        "relative_file_paths": [f.name for f in result.files],
        "duration": {"nanoseconds": duration},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": result.message_count,
        "topics_with_message_count": [
            {
                "topic_metadata": {
                    "name": t.name,
                    "type": t.type,
                    "serialization_format": t.serialization_format,
                    "offered_qos_profiles": t.offered_qos_profiles,
                    "type_description_hash": t.type_description_hash,
                },
                "message_count": t.count,
            }
            for t in result.topics
        ],
        "compression_format": "",
        "compression_mode": "",
        "files": [
            {
                "path": f.name,
                "starting_time": {"nanoseconds_since_epoch": f.start_time if f.count
                                  else NO_MESSAGE_START},
                "duration": {"nanoseconds": max(0, f.end_time - f.start_time) if f.count else 0},
                "message_count": f.count,
            }
            for f in result.files
        ],
        "custom_data": None,
        "ros_distro": "rosbags",
    }


def _yaml_text(data: Any) -> str:
    from ruamel.yaml import YAML

    yaml = YAML(typ="safe")
    yaml.default_flow_style = False
    out = StringIO()
    yaml.dump(data, out)
    return out.getvalue()


def _add_topic(topics: dict[tuple[str, str], TopicInfo], info: TopicInfo) -> TopicInfo:
    """One topic per (name, type) across the storage files."""
    return topics.setdefault((info.name, info.type), info)


def _mcap_topics(scan: McapScan, topics: dict[tuple[str, str], TopicInfo]) -> None:
    for channel in scan.channels.values():
        schema = scan.schemas.get(channel.schema_id)
        name = schema.name if schema else ""
        definition = schema.data.decode(errors="replace") if schema else ""
        info = _add_topic(topics, TopicInfo(
            channel.topic, name, channel.message_encoding,
            _qos_v9(channel.metadata.get("offered_qos_profiles", "")),
            _type_hash(name, schema.encoding if schema else "", definition)))
        info.count += scan.counts.get(channel.id, 0)


def _reindex_db3(path: Path, topics: dict[tuple[str, str], TopicInfo]) -> FileInfo:
    try:
        # read-write on purpose: opening rolls back what a killed writer left uncommitted
        conn = sqlite3.connect(f"file:{path}?mode=rw", uri=True)
        try:
            rows = conn.execute(
                "SELECT topics.id, name, type, serialization_format, offered_qos_profiles, "
                "type_description_hash, count(messages.id), min(messages.timestamp), "
                "max(messages.timestamp) FROM topics LEFT JOIN messages "
                "ON topics.id == messages.topic_id GROUP BY topics.id ORDER BY topics.id"
            ).fetchall()
        finally:
            conn.close()
    except sqlite3.Error as exc:
        raise BagError(f"{path}: not a readable rosbag2 sqlite3 file ({exc})") from exc
    starts, ends, total = [], [], 0
    for _id, name, msgtype, fmt, qos, digest, count, t0, t1 in rows:
        info = _add_topic(topics, TopicInfo(name, msgtype, fmt, _qos_v9(qos or ""), digest or ""))
        info.count += count
        total += count
        if count:
            starts.append(t0)
            ends.append(t1)
    return FileInfo(path.name, min(starts, default=NO_MESSAGE_START), max(ends, default=0), total)


def finish_db3(path: Path, serialized_metadata: str) -> bool:
    """Store the bag metadata row the writer's close() would have (True if it was missing).

    The write also clears the journal a killed writer left behind.
    """
    try:
        conn = sqlite3.connect(f"file:{path}?mode=rw", uri=True)
        try:
            with conn:
                if conn.execute("SELECT count(*) FROM metadata").fetchone()[0]:
                    return False
                conn.execute("INSERT INTO metadata(metadata_version, metadata) VALUES(?, ?)",
                             (9, serialized_metadata))
            return True
        finally:
            conn.close()
    except sqlite3.Error as exc:
        raise BagError(f"{path}: cannot write the bag metadata ({exc})") from exc


def storage_files(path: Path) -> tuple[str, list[Path]]:
    """The storage plugin and files of a bag directory; BagError if there are none or both."""
    mcap = sorted(path.glob("*.mcap"))
    db3 = sorted(path.glob("*.db3"))
    if mcap and db3:
        raise BagError(f"{path}: holds both .mcap and .db3 files; cannot tell which is the bag")
    if not mcap and not db3:
        raise BagError(f"{path}: no .mcap or .db3 storage file, not a rosbag2 bag")
    return ("mcap", mcap) if mcap else ("sqlite3", db3)


def reindex(path: str | Path, force: bool = False) -> ReindexResult:
    """Rebuild ``path``/metadata.yaml from the storage files (repairing a killed .mcap).

    ValueError for a path that is not a directory or already has metadata.yaml (unless
    ``force``); BagError when the storage files cannot be read (then nothing is changed).
    """
    path = Path(path)
    if not path.is_dir():
        raise ValueError(f"{path}: not a directory" if path.exists() else f"{path}: no such "
                         "directory")
    metadata_path = path / "metadata.yaml"
    if metadata_path.exists() and not force:
        raise ValueError(f"{metadata_path} exists; use --force to rebuild it")
    storage, files = storage_files(path)
    topics: dict[tuple[str, str], TopicInfo] = {}
    result = ReindexResult(path, storage, [], [])
    scans: list[McapScan] = []
    for file in files:
        if storage == "sqlite3":
            result.files.append(_reindex_db3(file, topics))
            continue
        try:
            scan = scan_mcap(file)
        except (CorruptRecord, OSError) as exc:
            raise BagError(f"{file}: cannot read ({exc})") from exc
        scans.append(scan)
        _mcap_topics(scan, topics)
        result.files.append(FileInfo(file.name, scan.start_time, scan.end_time,
                                     scan.message_count))
    result.topics = list(topics.values())
    info = metadata_dict(result)
    serialized = _yaml_text(info).strip()
    for scan in scans:  # every file read: only now change any
        if not scan.has_footer:
            repair_mcap(scan, serialized)
            result.repaired.append(scan.path.name)
            result.dropped_bytes += scan.torn_bytes
    if storage == "sqlite3":
        result.repaired += [f.name for f in files if finish_db3(f, serialized)]
    atomic_write_text(metadata_path, _yaml_text({"rosbag2_bagfile_information": info}))
    return result
