# expect: ../files/floating.urdf:1:49: error: URDF joint 'j': only revolute, continuous, prismatic and fixed joints are supported
actors:
  - {name: robot, urdf: ../files/floating.urdf}
