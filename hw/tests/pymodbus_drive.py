#!/usr/bin/env python3
"""An independent Modbus TCP peer for jl2p's tests: Debian's python3-pymodbus server.

Serves unit ids 1 and 2 on 127.0.0.1 (a free port, printed on the first line of stdout once
the socket listens), with values written by Python's own struct packing, which the test
reads back through jl2p's decoder:
  unit 1, holding 20-21: int32 -123456, big word order (ABCD)
  unit 1, holding 30-31: float32 1.5, little word order (CDAB)
  unit 2, input 5:       int16 -300
Exits after 60 s at the latest (the test normally terminates it first).
"""
import asyncio
import struct
import sys

from pymodbus.datastore import ModbusSequentialDataBlock, ModbusServerContext, ModbusSlaveContext
from pymodbus.server.async_io import ModbusTcpServer
from pymodbus.transaction import ModbusSocketFramer


def words(fmt, value, little_word_order=False):
    high_low = list(struct.unpack(">HH", struct.pack(fmt, value)))
    return high_low[::-1] if little_word_order else high_low


def make_context():
    unit1 = ModbusSlaveContext(hr=ModbusSequentialDataBlock(0, [0] * 200),
                               ir=ModbusSequentialDataBlock(0, [0] * 200), zero_mode=True)
    unit1.setValues(3, 20, words(">i", -123456))
    unit1.setValues(3, 30, words(">f", 1.5, little_word_order=True))
    unit2 = ModbusSlaveContext(hr=ModbusSequentialDataBlock(0, [0] * 200),
                               ir=ModbusSequentialDataBlock(0, [0] * 200), zero_mode=True)
    unit2.setValues(4, 5, list(struct.unpack(">H", struct.pack(">h", -300))))
    return ModbusServerContext(slaves={1: unit1, 2: unit2}, single=False)


async def main():
    server = ModbusTcpServer(make_context(), ModbusSocketFramer, None, address=("127.0.0.1", 0))
    task = asyncio.create_task(server.serve_forever())
    await server.serving
    print(server.server.sockets[0].getsockname()[1], flush=True)
    try:
        await asyncio.wait_for(task, timeout=60)
    except asyncio.TimeoutError:
        pass


if __name__ == "__main__":
    asyncio.run(main())
    sys.exit(0)
