Header header                  # frame_id world
Contact[] contacts
