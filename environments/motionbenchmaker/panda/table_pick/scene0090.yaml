fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1169574649852114, 0.9931369247914574]
          position: [0.918168832193783, -0.05568242931291342, 0.2235326632237275]
    - id: Cube
      primitive_poses:
        - position: [0.8477820451841607, 0.289851673486031, 0.2735326632237274]
          orientation: [0, 0, 0.07988421428624996, 0.9968041494234805]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.371905939774047, -0.270849086014785, 0.2735326632237274]
          orientation: [0, 0, -0.003641813059238408, 0.999993368576833]
    - primitive_poses:
        - orientation: [0, 0, -0.6759150456155738, 0.7369795459241028]
          position: [1.142441706765866, -0.3775507337831758, 0.3235326632237275]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, 0.363190502050506, 0.9317149023281217]
          position: [0.7000712843824378, 0.1609585329853035, 0.3235326632237275]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - orientation: [0, 0, -0.7221498780673932, 0.6917366215600047]
          position: [0.603750695024327, -0.2766126849203026, 0.3235326632237275]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitive_poses:
        - position: [1.086750872309009, 0.04080054526076493, 0.3235326632237275]
          orientation: [0, 0, 0.5240546239209929, 0.8516846547561056]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.1169574649852114, 0.9931369247914574]
          position: [1.753627149232859, 0.5799075579754138, -0.2264673367762726]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.1169574649852114, 0.9931369247914574]
          position: [0.8782494367412389, 0.7889861567676852, -0.2264673367762726]
    - primitive_poses:
        - orientation: [0, 0, -0.1169574649852114, 0.9931369247914574]
          position: [1.358700907069679, -1.073583676730978, -0.2264673367762726]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.1169574649852114, 0.9931369247914574]
          position: [0.4833231945780598, -0.864505077938707, -0.2264673367762726]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - position: [1.118475171905459, -0.1422987599816466, 0.1235326632237274]
          orientation: [0, 0, -0.1169574649852114, 0.9931369247914574]