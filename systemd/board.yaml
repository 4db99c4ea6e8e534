# /etc/bodynav/board.yaml: the board the bodynav service runs on. Replace it with your unit's board
# file (cameras, belt, buttons, audio backends; see board/ in the source tree). As shipped, every
# device is a null one, so the service starts, keeps time and answers on its control socket, but
# senses and cues nothing.
name: unconfigured
description: No devices configured yet (null backends)
clock: monotonic
cameras:
  backend: null
  devices:
    - {name: front, width: 320, height: 240}
belt: {backend: null, motors: 8}
buttons: {backend: null, names: [record, mark, home]}
audio: {backend: null}
storage:
  map_dir: /var/lib/bodynav
