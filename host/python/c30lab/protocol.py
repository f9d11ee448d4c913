"""The SCARA mailbox messages (firmware/include/scara_protocol.h), as signal
layouts: for each message type and word count, the name, kind and unit of
every word. tests/py/test_trace_py.py checks the constants against the header.
"""
JOINTS = 4

MSG_SAMPLE, MSG_CONFIG, MSG_RESET = 0x10, 0x11, 0x12
MSG_TORQUE, MSG_ACK = 0x20, 0x21
SAMPLE_WORDS, TORQUE_WORDS, ACK_WORDS = 21, 6, 3
CTRL_ADAPTIVE, CTRL_PID, CTRL_ADAPTIVE_CENTRAL = 1, 2, 3
ADAPTIVE_PARAMS, PID_PARAMS = 30, 4
STATUS_NOT_CONFIGURED, STATUS_MISSED_SAMPLE = 0x1, 0x2
ACK_CODES = {0: "OK", 1: "BAD_JOINT", 2: "BAD_KIND", 3: "BAD_LENGTH", 4: "BAD_TYPE"}

H2D, D2H = 0, 1  # directions, as the ID's bit 28

# A signal: (name, kind, unit); kind 'u' unsigned, 'f' C30 float, 'x' bit field.
def _sample():
    sig = [("index", "u", "")]
    for j in range(JOINTS):
        lin = j == 2  # the third joint (index 2, "joint 3" in the paper) is the prismatic one: m, m/s, m/s^2
        u = ("m", "m/s", "m/s^2") if lin else ("rad", "rad/s", "rad/s^2")
        sig += [(f"q{j}", "f", u[0]), (f"qd{j}", "f", u[1]), (f"qr{j}", "f", u[0]),
                (f"qrd{j}", "f", u[1]), (f"qrdd{j}", "f", u[2])]
    return sig


def _torque():
    return [("index", "u", "")] + [(f"tau{j}", "f", "N" if j == 2 else "N*m") for j in range(JOINTS)] + \
        [("status", "x", "")]


def _config_pid():
    return [("joint", "u", ""), ("kind", "u", "")] + [(n, "f", "") for n in ("Kp", "KiT", "Kd", "clamp")]


def _config_adaptive():
    sig = [("joint", "u", ""), ("kind", "u", "")]
    for block in ("w1", "w2", "k1", "k2T", "P0"):
        sig += [(f"{block}_{law}", "f", "") for law in "pvcbaf"]
    return sig


# (direction, type, word count) -> (message name, signals)
LAYOUTS = {
    (H2D, MSG_SAMPLE, SAMPLE_WORDS): ("SAMPLE", _sample()),
    (H2D, MSG_CONFIG, 2 + PID_PARAMS): ("CONFIG_PID", _config_pid()),
    (H2D, MSG_CONFIG, 2 + ADAPTIVE_PARAMS): ("CONFIG_ADAPTIVE", _config_adaptive()),
    (H2D, MSG_RESET, 0): ("RESET", []),
    (D2H, MSG_TORQUE, TORQUE_WORDS): ("TORQUE", _torque()),
    (D2H, MSG_ACK, ACK_WORDS): ("ACK", [("answers", "x", ""), ("joint", "u", ""), ("code", "u", "")]),
}

TYPE_NAMES = {(H2D, MSG_SAMPLE): "SAMPLE", (H2D, MSG_CONFIG): "CONFIG", (H2D, MSG_RESET): "RESET",
              (D2H, MSG_TORQUE): "TORQUE", (D2H, MSG_ACK): "ACK"}


def type_name(direction, mtype):
    return TYPE_NAMES.get((int(direction), int(mtype)), f"type 0x{int(mtype):02X}")


class UnknownMessage(KeyError, ValueError):
    """A message name that is no layout's; its text lists the names there are."""

    def __str__(self):
        names = ", ".join(n for n, _ in LAYOUTS.values())
        return f"no mailbox message '{self.args[0]}' (one of: {names})"


def layout(name):
    """(key, signals) of a message name such as 'TORQUE' (UnknownMessage, a KeyError, if none)."""
    for key, (n, sig) in LAYOUTS.items():
        if n == name:
            return key, sig
    raise UnknownMessage(name)
