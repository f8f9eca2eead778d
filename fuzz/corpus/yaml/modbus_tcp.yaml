# jl2p hardware config: two joints on Modbus TCP servo drives (one drive per joint, or a
# gateway with unit ids 1 and 2). Units: radians, rad/s, rad/s^2, seconds; registers in counts:
#   counts = offset + direction * scale * radians     (scale: counts per radian)
# Consecutive registers of one slave go in one request. The limits must fit each goal
# register's type (checked when the file is loaded).
backend: modbus
modbus:
  transport: tcp             # tcp | rtu
  host: 192.168.1.50
  port: 502
  # rtu instead: device: /dev/ttyUSB0, baud: 115200, parity: none, data_bits: 8, stop_bits: 1,
  #              rs485: true
  response_timeout_s: 0.02
  retries: 1                 # extra attempts of a failed request
  enable_sequence:           # written in order at activate (after goal := present)
    - {slave: 1, address: 200, value: 1}
    - {slave: 2, address: 200, value: 1}
  disable_sequence:          # written in order at deactivate
    - {slave: 1, address: 200, value: 0}
    - {slave: 2, address: 200, value: 0}
executor: {rate_hz: 100, tracking_tolerance: 0.1, stop_mode: torque_off}
joints:
  - name: shoulder_pitch
    slave: 1
    goal: {address: 0, type: int32, word_order: big}                  # holding registers 0-1
    present: {address: 100, type: int32, word_order: big, table: input}
    scale: 10430.378         # 65536 counts per revolution
    limits: {lower: -1.57, upper: 1.57, velocity: 1.0, acceleration: 5.0}
  - name: elbow
    slave: 2
    goal: {address: 0, type: float32, word_order: little}
    present: {address: 2, type: float32, word_order: little}
    scale: 57.29577951308232  # the drive takes degrees
    direction: -1
    limits: {lower: 0.0, upper: 2.4, velocity: 1.5, acceleration: 7.5}
