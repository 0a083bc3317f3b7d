"""The client end of LoLA's Unix stream socket: one 896-byte state in, one command out.

LoLA frames nothing: states follow one another on the byte stream, each exactly
:data:`~dmp_kick.lola.protocol.STATE_SIZE` bytes (nao_lola.md section 1). A reader that got part
of a state and then nothing can no longer tell where the next one starts, so a partial read ends
the connection; a whole cycle with no byte at all leaves the stream in step.
"""

from __future__ import annotations

import socket
import time

from dmp_kick.lola.protocol import STATE_SIZE


class LinkError(RuntimeError):
    """The connection to LoLA failed; the text says how."""


class LinkClosed(LinkError):
    """LoLA closed the connection, or the stream is out of step and had to be closed."""


class LinkSilent(LinkError):
    """No byte of the next state arrived in time; the stream is still in step."""


class LolaConnection:
    """A connected LoLA client socket."""

    def __init__(self, path: str) -> None:
        self.path = path
        self._socket = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        try:
            self._socket.connect(path)
        except OSError:
            self._socket.close()
            raise

    def receive(self, timeout: float) -> bytes:
        """The next state's bytes, waiting at most ``timeout`` s for all of them."""
        deadline = time.monotonic() + timeout
        data = bytearray()
        while len(data) < STATE_SIZE:
            remaining = deadline - time.monotonic()
            if remaining <= 0.0:
                if not data:
                    raise LinkSilent(f"no LoLA state for {timeout:.3f} s")
                self.close()
                raise LinkClosed(
                    f"a truncated LoLA state: {len(data)} of {STATE_SIZE} bytes in {timeout:.3f} s"
                )
            self._socket.settimeout(remaining)
            try:
                chunk = self._socket.recv(STATE_SIZE - len(data))
            except TimeoutError:
                continue
            except OSError as error:
                self.close()
                raise LinkClosed(f"LoLA socket error: {error}") from error
            if not chunk:
                self.close()
                raise LinkClosed(f"LoLA closed the connection ({len(data)} bytes of a state read)")
            data += chunk
        return bytes(data)

    def send(self, data: bytes) -> None:
        try:
            self._socket.sendall(data)
        except OSError as error:
            self.close()
            raise LinkClosed(f"LoLA socket error while sending: {error}") from error

    def close(self) -> None:
        self._socket.close()
