"""Per-process Cyclone DDS configuration: the project's loopback profile plus fault injection.

Cyclone's Internal/Test/XmitLossiness drops that many of every thousand UDP packets a process
sends (data, fragments, heartbeats, acknowledgements and discovery alike), which is what a lossy
wireless link does to the sender's side. Each process of a run gets its own file, made from
deploy/cyclonedds/loopback.xml, so the loss sits exactly where the experiment puts it.
"""

import re
from pathlib import Path

# Discovery is announced every second instead of Cyclone's 30 s, so that a participant whose
# first announcement was lost is found within a second or two even at high loss.
SPDP_INTERVAL = "1s"


def loss_per_mille(share):
    """A loss share 0..1 as Cyclone's per-mille integer."""
    if not 0.0 <= share <= 1.0:
        raise ValueError(f"loss share {share} is not within [0, 1]")
    return int(round(share * 1000))


def config_xml(loopback_xml, per_mille):
    """The loopback profile's text with XmitLossiness = per_mille and a short SPDP interval."""
    if not 0 <= per_mille <= 1000:
        raise ValueError(f"XmitLossiness {per_mille} is not within [0, 1000] per mille")
    text = loopback_xml
    if "</Internal>" not in text or "</Discovery>" not in text:
        raise ValueError("the loopback profile has no <Internal> or <Discovery> section")
    if "<SPDPInterval>" not in text:
        text = text.replace("</Discovery>",
                            f"  <SPDPInterval>{SPDP_INTERVAL}</SPDPInterval>\n    </Discovery>", 1)
    if per_mille > 0:
        text = text.replace(
            "</Internal>",
            f"  <Test><XmitLossiness>{per_mille}</XmitLossiness></Test>\n    </Internal>", 1)
    return text


def write_configs(loopback_path, out_dir, loss_by_process):
    """Writes out_dir/<process>.xml for each process; returns {process: path}."""
    base = Path(loopback_path).read_text()
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = {}
    for process, per_mille in loss_by_process.items():
        if not re.fullmatch(r"[a-z0-9-]+", process):
            raise ValueError(f"process name {process!r} is not a program name")
        path = out_dir / f"{process}.xml"
        path.write_text(config_xml(base, per_mille))
        paths[process] = path
    return paths
