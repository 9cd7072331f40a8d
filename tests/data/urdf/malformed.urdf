<?xml version="1.0"?>
<!-- not well-formed: the link element is never closed -->
<robot name="malformed">
  <link name="a">
</robot>
