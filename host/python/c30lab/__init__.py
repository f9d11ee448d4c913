"""c30lab's Python side: C30 number formats, the SCARA mailbox protocol, and
traces (candump CAN FD logs + JSON sidecar, docs/traces.md) read into numpy."""

__all__ = ["c30float", "protocol", "trace"]
