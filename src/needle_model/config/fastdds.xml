<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS profile of the cell (FASTRTPS_DEFAULT_PROFILES_FILE, set by the nodes and
     start_cell.py unless the user sets it). Measured: with the default 512 kB shared-
     memory segment, the left image of each 2 x 300 kB stereo pair published back to back
     was lost to best-effort readers about 15 % of the time (135 of 170 left against 157
     right in 6 s); with an 8 MB segment both arrive (170 / 170). UDPv4 stays for
     discovery and for readers that cannot share memory. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>shm_big</transport_id>
      <type>SHM</type>
      <segment_size>8388608</segment_size>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>udp</transport_id>
      <type>UDPv4</type>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="cell_participant" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>shm_big</transport_id>
        <transport_id>udp</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
