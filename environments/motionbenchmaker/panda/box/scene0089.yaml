robot_model_name: panda
allowed_collision_matrix:
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.617668867726464, 0.7864382810122533]
          position: [0.2214762530482408, -0.5381510905807907, -0.4249066061334725]
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
      primitive_poses:
        - orientation: [0, 0, -0.617668867726464, 0.7864382810122533]
          position: [0.0565954431406917, -0.5783684683007936, -0.5349066061334726]
    - primitive_poses:
        - orientation: [0, 0, -0.617668867726464, 0.7864382810122533]
          position: [0.1395350620297472, -0.9183993780995031, -0.1749066061334725]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - id: side_cap
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.08029247710899329, -0.6755201568147107, 0.3750933938665276]
          orientation: [0.2365121936452086, 0.3011358556784935, -0.5705933862354378, 0.7265000800180887]
    - id: side_front
      primitive_poses:
        - orientation: [0, 0, -0.617668867726464, 0.7864382810122533]
          position: [-0.02634417574836383, -0.238337558502084, -0.2749066061334726]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.617668867726464, 0.7864382810122533]
          position: [-0.2834354666580179, -0.6613080871898491, -0.1749066061334725]
    - id: side_right
      primitive_poses:
        - position: [0.3966263529394013, -0.495428849411738, -0.1749066061334725]
          orientation: [0, 0, -0.617668867726464, 0.7864382810122533]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box