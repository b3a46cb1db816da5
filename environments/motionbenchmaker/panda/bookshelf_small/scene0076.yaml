world:
  collision_objects:
    - primitive_poses:
        - position: [0.3292629103971181, -1.088970417397446, 0.04745543511364764]
          orientation: [0, 0, -0.4571632469582757, 0.8893828003905667]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.2710142003677353, -0.8847133440481977, 0.04745543511364764]
          orientation: [0, 0, -0.4571632469582757, 0.8893828003905667]
    - primitive_poses:
        - position: [0.5555035744418109, -0.4351560416627926, 0.04745543511364764]
          orientation: [0, 0, -0.4571632469582757, 0.8893828003905667]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.4571632469582757, 0.8893828003905667]
          position: [0.6430351375758665, -0.9873743273818522, -0.03254456488635243]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.6430351375758665, -0.9873743273818522, 0.2674554351136476]
          orientation: [0, 0, -0.4571632469582757, 0.8893828003905667]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.4571632469582757, 0.8893828003905667]
          position: [0.236442008760471, -1.278376093012419, 0.1174554351136475]
    - primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - orientation: [0, 0, -0.4571632469582757, 0.8893828003905667]
          position: [1.049628266391262, -0.6963725617512856, 0.1174554351136475]
      id: side_right
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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