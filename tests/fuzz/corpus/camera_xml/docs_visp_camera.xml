<?xml version="1.0"?>
<root>
  <camera>
    <name>down</name>
    <image_width>320</image_width>
    <image_height>240</image_height>
    <model>
      <type>perspectiveProjWithoutDistortion</type>
      <px>256</px><py>256</py><u0>159.5</u0><v0>119.5</v0>
    </model>
  </camera>
</root>
