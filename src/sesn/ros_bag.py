"""rosbag2 bags without ROS: writing raw CDR messages and reading episodes back (``rosbags``).

A bag written here is a standard rosbag2 directory (``metadata.yaml`` plus one ``.mcap`` file by
default, or ``.db3`` with ``storage="sqlite3"``) with the message definitions embedded, the
custom ``sesn_msgs`` types included, so ``ros2 bag info`` / Foxglove / rosbags read it as is.

    writer = BagWriter(path, {"/odom": "nav_msgs/msg/Odometry", ...})
    writer.write("/odom", t_ns, cdr_bytes)      # from an rclpy subscription created raw=True
    writer.close()

    metrics_from_bag(path)  -> the ``sesn.metrics.aggregate`` dict of the episodes in the bag
    episodes_from_bag(path) -> list[EpisodeMetrics] (each with its /odom trajectory)

Crash safety: the writer hands what it holds to the file at least every ``flush_interval_s``
(0.5 s; MCAP: the pending chunk is closed and written, sqlite3: the transaction is committed), so
a recorder killed with SIGKILL loses at most the last interval. Such a bag has no metadata.yaml
(and an .mcap no summary): ``sesn bag reindex DIR`` (sesn.bag_reindex) rebuilds it.

Time stamps: the bag time of a message is its arrival time at the recorder (wall clock, ns),
as ``ros2 bag record`` does; episodes are cut from the /odom stream by /episode messages in
arrival order. This module never imports rclpy.
"""

from __future__ import annotations

import math
import os
import sys
import time
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from sesn.metrics import STYLE_KEYS, EpisodeMetrics, aggregate
from sesn.outcome import Outcome

CUSTOM_TYPES = ("sesn_msgs/msg/Preference", "sesn_msgs/msg/EpisodeOutcome", "sesn_msgs/msg/Person",
                "sesn_msgs/msg/People")
FLUSH_INTERVAL_S = 0.5  # a killed recorder loses at most this much (plus one write)
FLUSH_CHUNK_BYTES = 256 * 1024
"""A burst writes its chunk out at this size (rosbags' own limit is 1 MiB): the chunk, its copy
and its record are buffers of that size, and their high-water mark stays in the process."""
TRANSIENT_LOCAL_TOPICS = ("/preference", "/world_markers/static")


class BagError(RuntimeError):
    """A bag that cannot be written or read; the message names the path and the problem."""


# -- types -----------------------------------------------------------------------------------------
def msg_definition_dirs() -> list[Path]:
    """Where the sesn_msgs .msg files are: the ament prefixes, the venv, then the source tree."""
    prefixes = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    prefixes.append(sys.prefix)
    dirs = [Path(p) / "share" / "sesn_msgs" / "msg" for p in prefixes]
    dirs.append(Path(__file__).resolve().parents[2] / "sesn_msgs" / "msg")
    return [d for d in dirs if d.is_dir()]


def typestore():
    """A ROS 2 Jazzy typestore with the sesn_msgs types registered from their .msg text."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    dirs = msg_definition_dirs()
    if not dirs:
        raise BagError("cannot find the sesn_msgs .msg files (share/sesn_msgs/msg)")
    types: dict[str, Any] = {}
    for name in CUSTOM_TYPES:
        path = dirs[0] / f"{name.rsplit('/', 1)[1]}.msg"
        types.update(get_types_from_msg(path.read_text(), name))
    store.register(types)
    return store


def bag_typestore(connections: Sequence[Any]):
    """The typestore to decode a bag with: Jazzy's types, and our sesn_msgs types as the bag
    itself defines them (its embedded message definitions), so bags recorded with an older
    sesn_msgs still read; ours where the bag embeds none."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    embedded: dict[str, Any] = {}
    for conn in connections:
        msgdef = getattr(conn, "msgdef", None)
        data = getattr(msgdef, "data", "") if msgdef is not None else ""
        if conn.msgtype in CUSTOM_TYPES and data:
            try:
                types = get_types_from_msg(data, conn.msgtype)
            except Exception:  # noqa: BLE001  (a damaged definition: fall back to ours)
                continue
            embedded.update({k: v for k, v in types.items() if k in CUSTOM_TYPES})
    if not embedded:
        return typestore()
    store = get_typestore(Stores.ROS2_JAZZY)
    if any(name not in embedded for name in CUSTOM_TYPES):  # the bag embeds only some of them
        ours = typestore().fielddefs
        embedded = {**{name: ours[name] for name in CUSTOM_TYPES}, **embedded}
    store.register(embedded)
    return store


def _qos(transient_local: bool):
    from rosbags.interfaces import (
        Qos,
        QosDurability,
        QosHistory,
        QosLiveliness,
        QosReliability,
        QosTime,
    )

    infinite = QosTime(sec=9223372036, nsec=854775807)
    return Qos(QosHistory.KEEP_LAST, 1 if transient_local else 10, QosReliability.RELIABLE,
               QosDurability.TRANSIENT_LOCAL if transient_local else QosDurability.VOLATILE,
               infinite, infinite, QosLiveliness.AUTOMATIC, infinite, False)


# -- writing ---------------------------------------------------------------------------------------
class BagWriter:
    """A rosbag2 bag (version 9) open for writing raw CDR messages of the given topics."""

    def __init__(self, path: str | Path, topics: Mapping[str, str], storage: str = "mcap",
                 flush_interval_s: float | None = FLUSH_INTERVAL_S) -> None:
        """``flush_interval_s``: write() flushes when the last flush is older than this (None:
        only close() writes, as rosbags does; the MCAP chunk then stays in memory up to 1 MiB)."""
        from rosbags.rosbag2 import StoragePlugin, Writer

        self.path = Path(path)
        if self.path.exists():
            raise BagError(f"{self.path}: already exists; choose a new bag directory")
        plugins = {"mcap": StoragePlugin.MCAP, "sqlite3": StoragePlugin.SQLITE3}
        if storage not in plugins:
            raise BagError(f"storage must be one of {sorted(plugins)}, got '{storage}'")
        self.store = typestore()
        unknown = [t for t in topics.values() if t not in self.store.fielddefs]
        if unknown:
            raise BagError(f"unknown message types {unknown}")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._writer = Writer(self.path, version=9, storage_plugin=plugins[storage])
        self._writer.open()
        self.storage = storage
        self._check_flushable()
        self.flush_interval_s = flush_interval_s
        self.flushes = 0
        self._unflushed = False
        self._last_flush = time.monotonic()
        self._connections = {
            topic: self._writer.add_connection(
                topic, msgtype, typestore=self.store,
                offered_qos_profiles=[_qos(topic in TRANSIENT_LOCAL_TOPICS)])
            for topic, msgtype in topics.items()
        }
        self.counts = dict.fromkeys(topics, 0)
        self.closed = False
        self.flush()  # the schemas and channels are on disk before the first message

    def add_topic(self, topic: str, msgtype: str) -> None:
        """Add a connection while the bag is open (a topic whose type became known late)."""
        if msgtype not in self.store.fielddefs:
            raise BagError(f"unknown message type {msgtype}")
        self._connections[topic] = self._writer.add_connection(
            topic, msgtype, typestore=self.store,
            offered_qos_profiles=[_qos(topic in TRANSIENT_LOCAL_TOPICS)])
        self.counts[topic] = 0
        self.flush()

    def write(self, topic: str, t_ns: int, data: bytes | memoryview) -> None:
        """Append one serialised message (CDR bytes as received) at bag time ``t_ns``."""
        self._writer.write(self._connections[topic], int(t_ns), data)
        self.counts[topic] += 1
        self._unflushed = True
        if self.flush_interval_s is not None and (
                time.monotonic() - self._last_flush >= self.flush_interval_s
                or (self.storage == "mcap" and self._pending_bytes() >= FLUSH_CHUNK_BYTES)):
            self.flush()

    def _pending_bytes(self) -> int:
        """Bytes of the MCAP chunk not yet in the file."""
        storage: Any = self._writer.storage
        return int(storage.chunk.bio.tell())

    def _check_flushable(self) -> None:
        """flush() drives rosbags' storage writers; say so plainly if their insides change."""
        storage = self._writer.storage
        needed = ("chunk", "close_chunk", "bio") if self.storage == "mcap" else ("conn",)
        missing = [name for name in needed if not hasattr(storage, name)]
        if missing:
            self._writer.abort()
            raise BagError(f"this rosbags version's {type(storage).__name__} has no {missing}: "
                           "BagWriter.flush cannot work (written for rosbags 0.11)")

    def flush_if_older(self, seconds: float) -> None:
        """flush() unless the last flush is younger than ``seconds`` (a burst of messages that
        each ask for a flush then makes a few chunks, not one per message)."""
        if time.monotonic() - self._last_flush >= seconds:
            self.flush()

    def flush(self) -> None:
        """Put everything written so far into the storage file (readable after a SIGKILL).

        MCAP: the pending chunk is closed and written (a chunk of its own, with its message
        indexes; schemas and channels still without a message go out as data-section records),
        then Python's file buffer is flushed (the OS has the bytes: enough for a killed
        process; no fsync, which a power loss would need). sqlite3: the transaction is
        committed. Cheap when nothing is pending; a no-op once closed.
        """
        if self.closed:
            return
        storage: Any = self._writer.storage
        if self.storage == "mcap":
            pending = storage.chunk
            if pending.msgs:
                storage.close_chunk()
            elif pending.bio.tell():
                storage.bio.write(pending.bio.getbuffer())
                pending.bio.seek(0)
                pending.bio.truncate()
            storage.bio.flush()
        else:
            storage.conn.commit()
        if self._unflushed:
            self.flushes += 1
        self._unflushed = False
        self._last_flush = time.monotonic()

    def close(self) -> None:
        """Finish the storage file and write metadata.yaml (idempotent)."""
        if not self.closed:
            self.closed = True
            self._writer.close()

    def __enter__(self) -> BagWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


# -- reading ---------------------------------------------------------------------------------------
def require_metadata(path: Path) -> None:
    """BagError unless ``path`` has a metadata.yaml; says to reindex a bag left without one."""
    if (path / "metadata.yaml").is_file():
        return
    if path.is_dir() and (any(path.glob("*.mcap")) or any(path.glob("*.db3"))):
        raise BagError(f"{path}: no metadata.yaml (the recorder did not close the bag, e.g. it "
                       f"was killed): run `sesn bag reindex {path}` to rebuild it")
    raise BagError(f"{path}: not a rosbag2 bag (no metadata.yaml)")


def read_messages(path: str | Path, topics: Sequence[str] | None = None
                  ) -> Iterator[tuple[str, int, Any]]:
    """(topic, bag time ns, decoded message) in bag-time order; BagError if unreadable."""
    from rosbags.rosbag2 import Reader

    path = Path(path)
    require_metadata(path)
    try:
        with Reader(path) as reader:
            store = bag_typestore(reader.connections)
            conns = [c for c in reader.connections if topics is None or c.topic in topics]
            for conn, t, raw in reader.messages(connections=conns):
                yield conn.topic, t, store.deserialize_cdr(raw, conn.msgtype)
    except BagError:
        raise
    except Exception as exc:  # rosbags raises several types for broken files
        raise BagError(f"{path}: cannot read the bag ({type(exc).__name__}: {exc})") from exc


def bag_summary(path: str | Path) -> dict[str, Any]:
    """Topics with type and message count, duration (s) and storage of a bag."""
    import yaml
    from rosbags.rosbag2 import Reader

    require_metadata(Path(path))
    try:
        with Reader(Path(path)) as reader:
            meta = yaml.safe_load((Path(path) / "metadata.yaml").read_text())
            return {
                "topics": {c.topic: {"type": c.msgtype, "count": c.msgcount}
                           for c in reader.connections},
                "duration_s": reader.duration / 1e9,
                "messages": reader.message_count,
                "storage": meta["rosbag2_bagfile_information"]["storage_identifier"],
            }
    except Exception as exc:
        raise BagError(f"{path}: cannot read the bag ({type(exc).__name__}: {exc})") from exc


@dataclass
class BagEpisode:
    """One episode as recorded: its outcome message values and the /odom track."""

    metrics: EpisodeMetrics
    episode: int
    trajectory: np.ndarray
    """(K, 2) robot positions from /odom during the episode (final pose included)."""
    preferences: np.ndarray
    """(K, 3) the preference in force (last /preference recorded) at each position."""
    extra: dict[str, Any] = field(default_factory=dict)


def outcome_metrics(msg: Any) -> EpisodeMetrics:
    """EpisodeMetrics of an EpisodeOutcome message (rclpy's or rosbags'); ValueError for an
    unknown status."""
    pref = msg.preference
    m = EpisodeMetrics(
        outcome=Outcome.from_status(msg.status).value,
        steps=int(msg.steps), time=float(msg.time), path_length=float(msg.path_length),
        avg_curvature=float(msg.average_curvature),
        vector_return=np.asarray(msg.vector_return, dtype=np.float64).copy(),
        goal=(float(msg.goal.x), float(msg.goal.y)),
        preference=np.array([pref.safety, pref.efficiency, pref.smoothness], dtype=np.float64),
        scenario=str(msg.scenario), seed=None if int(msg.seed) < 0 else int(msg.seed))
    for key in STYLE_KEYS:  # bags recorded before the style fields existed carry none
        setattr(m, key, float(getattr(msg, key, math.nan)))
    return m


def _stamp_ns(header: Any) -> int:
    return int(header.stamp.sec) * 1_000_000_000 + int(header.stamp.nanosec)


def recorded_episodes(path: str | Path, include_aborted: bool = False) -> list[BagEpisode]:
    """The episodes of a bag, each with its /odom track.

    The sim stamps /odom and /episode with sim time: an episode's track is the odometry
    stamped after the previous /episode and up to its own (the final pose shares the stamp of
    the /episode message). The preference at each pose is the last /preference recorded
    before it (by bag time).
    """
    outcomes: list[tuple[int, Any]] = []
    odom: dict[int, tuple[int, float, float]] = {}  # stamp -> (bag time, x, y)
    prefs: list[tuple[int, np.ndarray]] = []
    for topic, t, msg in read_messages(path, ("/odom", "/episode", "/preference")):
        if topic == "/preference":
            prefs.append((t, np.array([msg.safety, msg.efficiency, msg.smoothness],
                                      dtype=np.float64)))
        elif topic == "/odom":
            p = msg.pose.pose.position
            odom.setdefault(_stamp_ns(msg.header), (t, float(p.x), float(p.y)))
        else:
            outcomes.append((_stamp_ns(msg.header), msg))
    outcomes.sort(key=lambda x: x[0])
    stamps = np.array(sorted(odom), dtype=np.int64)
    pref_times = np.array([t for t, _ in prefs], dtype=np.int64)
    episodes: list[BagEpisode] = []
    previous_end = -1
    for end, msg in outcomes:
        sel = stamps[(stamps > previous_end) & (stamps <= end)]
        previous_end = end
        xy = np.array([odom[s][1:] for s in sel], dtype=np.float64).reshape(-1, 2)
        w = np.full((len(sel), 3), np.nan)
        for k, s in enumerate(sel):
            i = int(np.searchsorted(pref_times, odom[s][0], side="right")) - 1
            if i >= 0:
                w[k] = prefs[i][1]
        m = outcome_metrics(msg)
        m.trajectory = xy
        if include_aborted or m.outcome != "aborted":
            episodes.append(BagEpisode(m, int(msg.episode), xy, w))
    return episodes


def episodes_from_bag(path: str | Path) -> list[EpisodeMetrics]:
    """EpisodeMetrics of every finished (not aborted) episode in the bag."""
    return [e.metrics for e in recorded_episodes(path)]


def metrics_from_bag(path: str | Path) -> dict[str, Any]:
    """``sesn.metrics.aggregate`` over the bag's finished episodes, plus provenance keys.

    Aborted episodes (reset from outside) are not part of the table; their count is returned
    as ``aborted``. Raises BagError when the bag is unreadable or holds no finished episode.
    """
    all_eps = recorded_episodes(path, include_aborted=True)
    done = [e.metrics for e in all_eps if e.metrics.outcome != "aborted"]
    if not done:
        raise BagError(f"{path}: the bag holds no finished episode on /episode")
    result: dict[str, Any] = dict(aggregate(done))
    result["n"] = int(result["n"])
    result["aborted"] = len(all_eps) - len(done)
    result["scenarios"] = sorted({m.scenario for m in done})
    result["bag"] = str(path)
    return result


def path_length_from_odom(xy: np.ndarray) -> float:
    """Length of a recorded track (m), for cross-checking /episode against /odom."""
    pts = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    return float(np.hypot(*np.diff(pts, axis=0).T).sum()) if len(pts) > 1 else 0.0


def bag_result(path: str | Path) -> dict[str, Any]:
    """The `sesn evaluate --json` keys for the episodes of a bag (plus bag provenance)."""
    episodes = episodes_from_bag(path)
    metrics = metrics_from_bag(path)
    prefs = sorted({tuple(round(float(x), 4) for x in e.preference) for e in episodes})
    keys = ("sr", "cr", "tr", "at", "ap", "ac", "at_std", "ap_std", "ac_std",
            *STYLE_KEYS, *(f"{k}_std" for k in STYLE_KEYS))
    return {
        "checkpoint": None, "map": ",".join(metrics["scenarios"]), "episodes": len(episodes),
        "seed": None, "preference": list(prefs[0]) if len(prefs) == 1 else None,
        **{k: float(metrics[k]) for k in keys}, "n": int(metrics["n"]),
        "vector_return": np.mean([e.vector_return for e in episodes], axis=0).tolist(),
        "bag": str(path), "aborted": metrics["aborted"],
        "preferences": [list(p) for p in prefs],
        "per_episode": [e.as_dict() for e in episodes],
    }


def print_bag_metrics(path: str | Path, as_json: bool = False) -> int:
    """`sesn evaluate --bag BAG [--json]`: the metrics table of a bag; 1 if it is unreadable."""
    import json

    from sesn.commands.evaluate import HEADER, format_row
    from sesn.jsonio import strict_json

    try:
        result = bag_result(path)
    except BagError as exc:
        print(f"sesn evaluate: {exc}", file=sys.stderr)
        return 1
    if as_json:
        print(json.dumps(strict_json(result), allow_nan=False))
        return 0
    print(HEADER)
    episodes = episodes_from_bag(path)
    for w in result["preferences"]:
        eps = [e for e in episodes if np.allclose(e.preference, w, atol=1e-4)]
        print(format_row(result["map"], np.asarray(w), aggregate(eps)))
    if len(result["preferences"]) > 1:
        print(format_row(result["map"], None, result))
    print(f"{result['n']} episodes from {path}"
          + (f" ({result['aborted']} aborted ones left out)" if result["aborted"] else ""))
    return 0
