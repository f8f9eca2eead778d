# jl2p hardware config: a 4-joint arm of Dynamixel X-series servos (XM430/XL430) on a U2D2
# adapter, Protocol 2.0. Units: radians, rad/s, rad/s^2, seconds; servo positions in counts.
#   counts = zero_offset + direction * radians * counts_per_revolution / (2 pi)
# The limits must map into each servo's position_range (checked when the file is loaded).
backend: dynamixel
dynamixel:
  device: /dev/ttyUSB0
  baud: 1000000              # up to 4000000
  reply_timeout_s: 0.01      # per status packet
  sync_read: true            # one Sync Read per cycle (false: one Read per servo)
  # control_table: X-series defaults shown; override for other models.
  control_table: {torque_enable: 64, goal_position: 116, goal_position_size: 4,
                  present_position: 132, present_position_size: 4,
                  present_velocity: 128, present_velocity_size: 4, velocity_unit_rpm: 0.229}
executor: {rate_hz: 100, tracking_tolerance: 0.15, stop_mode: hold, fault_deadline_s: 0.03}
gpio:                        # optional safety lines (libgpiod; not opened in a dry run)
  chip: gpiochip0            # name, number or /dev path
  enable: {offset: 17}       # output: asserted while the servos may move
  estop: {offset: 27, active_low: true}   # input: pressed = stop now (unreadable = pressed)
joints:
  - name: shoulder_pitch
    id: 1
    limits: {lower: -1.57, upper: 1.57, velocity: 1.5, acceleration: 7.5}
  - name: shoulder_roll
    id: 2
    direction: -1
    limits: {lower: -0.5, upper: 2.5, velocity: 1.5, acceleration: 7.5}
  - name: elbow
    id: 3
    limits: {lower: 0.0, upper: 2.4, velocity: 2.0, acceleration: 10.0}
  - name: wrist
    id: 4
    zero_offset: 1024        # horn mounted a quarter turn off
    limits: {lower: -1.5, upper: 1.5, velocity: 3.0, acceleration: 15.0}
