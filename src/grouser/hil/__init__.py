"""Hardware in the loop: the UDP packets of ``grouser realtime --udp`` (udp.py) and the FMI
co-simulation FMU of ``grouser fmu`` (fmu.py)."""
