fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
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
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6132121723913938, 0.7899182436372943]
          position: [0.1839270896365585, -0.6049868762240007, -0.3700921286366411]
      id: Can1
    - id: base
      primitive_poses:
        - orientation: [0, 0, -0.6132121723913937, 0.7899182436372942]
          position: [0.07853944550554046, -0.6319590717634536, -0.4800921286366412]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [0.1653190276472599, -0.971030309298147, -0.1200921286366411]
          orientation: [0, 0, -0.6132121723913937, 0.7899182436372942]
      id: side_back
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
      primitive_poses:
        - position: [0.103333611831746, -0.7288365682019374, 0.429907871363359]
          orientation: [0.234805676051104, 0.3024683715899418, -0.5664763568439166, 0.7297148181438805]
    - primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      id: side_front
      primitive_poses:
        - position: [-0.008240136636179007, -0.2928878342287601, -0.2200921286366412]
          orientation: [0, 0, -0.6132121723913937, 0.7899182436372942]
    - primitive_poses:
        - orientation: [0, 0, -0.6132121723913937, 0.7899182436372942]
          position: [-0.2605317920291531, -0.718738653905173, -0.1200921286366411]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitive_poses:
        - position: [0.417610683040234, -0.5451794896217341, -0.1200921286366411]
          orientation: [0, 0, -0.6132121723913937, 0.7899182436372942]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right