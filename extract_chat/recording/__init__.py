"""Session recordings: every turn written to MCAP as it happens, readable by Foxglove.

`SessionRecorder` writes (recorder.py), `read_session` reads back, even a file whose
writer was killed (reader.py); `foxglove.py` builds the Foxglove messages and
`schemas.py` names the topics and schemas.
"""

from extract_chat.recording.reader import SessionLog, read_session
from extract_chat.recording.recorder import SessionRecorder

__all__ = ["SessionLog", "SessionRecorder", "read_session"]
