"""Builds c30lab_mailbox.dbc (host/trace/) from the SCARA layouts with cantools.

The DBC describes the *bus view* of a trace (c30trace export --bus-view): the
sequence bits of the ID are 0 and C30 float words are replaced by IEEE
singles, because a DBC signal can only be an integer or an IEEE float. The
canonical log keeps the C30 words; c30lab.trace decodes those itself.

    python -m c30lab.dbc > host/trace/c30lab_mailbox.dbc
"""
import sys

import cantools
from cantools.database import can as dbc_can
from cantools.database.can.formats.dbc import DbcSpecifics
from cantools.database.can.formats.dbc.dbc_attribute import DbcAttribute
from cantools.database.can.formats.dbc.dbc_attribute_definition import DbcAttributeDefinition
from cantools.database.conversion import BaseConversion

from . import protocol, trace


def _fd_specifics():
    """DBC attributes that mark the bus CAN FD (cantools then writes VFrameFormat per message)."""
    bus_type = DbcAttributeDefinition("BusType", default_value="CAN", kind=None, type_name="STRING")
    return DbcSpecifics(attributes={"BusType": DbcAttribute("CAN FD", definition=bus_type)},
                        attribute_definitions={"BusType": bus_type})


def build():
    messages = []
    for (d, mtype, nwords), (name, sig) in protocol.LAYOUTS.items():
        for fr in range(trace.frame_count(nwords)):
            nw = trace.words_in_frame(nwords, fr)
            signals = []
            for k in range(fr * trace.WORDS_PER_FRAME, fr * trace.WORDS_PER_FRAME + nw):
                sname, kind, unit = sig[k]
                choices = None
                if name == "ACK" and sname == "code":
                    choices = dict(protocol.ACK_CODES)
                signals.append(dbc_can.Signal(
                    sname, start=32 * (k - fr * trace.WORDS_PER_FRAME), length=32, byte_order="little_endian",
                    is_signed=False, conversion=BaseConversion.factory(scale=1, offset=0, choices=choices,
                                                                      is_float=kind == "f"),
                    unit=unit or None,
                    comment=("bit 0: not configured (tau = 0), bit 1: missed sample" if name == "TORQUE"
                             and sname == "status" else {"f": "C30 float in the log; IEEE single in the bus view",
                                                         "u": "unsigned word", "x": "bit field"}[kind])))
            frame_id = trace.encode_id(d, False, mtype, nwords, fr, 0)
            mname = name if trace.frame_count(nwords) == 1 else f"{name}_F{fr}"
            messages.append(dbc_can.Message(
                frame_id=frame_id, name=mname, length=trace.fd_length(4 * nw), signals=signals,
                is_extended_frame=True, is_fd=True, bus_name="c30mbx",
                senders=["HOST" if d == protocol.H2D else "DSP"],
                comment=f"{'host->DSP' if d == protocol.H2D else 'DSP->host'} {name}, {nwords} words, frame {fr}"))
    # A CAN FD bus (nominal 1 Mbit/s, data 5 Mbit/s: nominal only, the emulator has no bit timing),
    # so the writer marks every message ExtendedCAN_FD (VFrameFormat) for CANalyzer and SavvyCAN.
    bus = dbc_can.Bus("c30mbx", baudrate=1_000_000, fd_baudrate=5_000_000)
    db = dbc_can.Database(messages=messages, nodes=[dbc_can.Node("HOST"), dbc_can.Node("DSP")], buses=[bus],
                          dbc_specifics=_fd_specifics())
    return db


def dbc_text():
    return build().as_dbc_string()


if __name__ == "__main__":
    import argparse

    argparse.ArgumentParser(prog="python -m c30lab.dbc",
                            description="Print the DBC of the c30lab mailbox messages (docs/traces.md) "
                                        "on standard output, e.g. > c30lab.dbc.").parse_args()
    sys.stdout.write(dbc_text())
