# expect: CM117 6
servers: [operational_server]
frames:
  robot:
    current_position:
      if_read: {server: opertional_server, service: GET_POSITION}
