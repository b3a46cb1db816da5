world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.6039499192968816, 0.7970222675567417]
          position: [-0.01597173461331314, -1.10883757871429, 0.3707323418918814]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.03487758236903077, -0.9064053500228872, 0.3707323418918814]
          orientation: [0, 0, -0.6039499192968816, 0.7970222675567417]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.6039499192968816, 0.7970222675567417]
          position: [-0.0656952756832932, -0.7073199021241023, 0.3707323418918814]
    - primitive_poses:
        - position: [0.2925378723221182, -1.126030007742573, 0.2907323418918813]
          orientation: [0, 0, -0.6039499192968816, 0.7970222675567417]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_bottom
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.2925378723221182, -1.126030007742573, 0.5907323418918813]
          orientation: [0, 0, -0.6039499192968816, 0.7970222675567417]
      id: shelf_top
    - primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.6039499192968816, 0.7970222675567417]
          position: [-0.1888236618465935, -1.261274502723863, 0.4407323418918812]
    - primitive_poses:
        - position: [0.7738994064908299, -0.9907855127612827, 0.4407323418918812]
          orientation: [0, 0, -0.6039499192968816, 0.7970222675567417]
      id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
name: ""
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