name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [1.058102993832924, 0.0485283506402385, 0.1482278172010806]
          orientation: [0, 0, -0.100273147139003, 0.9949599469138644]
    - id: Can2
      primitive_poses:
        - position: [0.7982139450281946, -0.225422026937743, 0.1482278172010806]
          orientation: [0, 0, -0.100273147139003, 0.9949599469138644]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.100273147139003, 0.9949599469138644]
          position: [0.7079418827838729, 0.3335924769981636, 0.1482278172010806]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - position: [1.110498319627261, -0.1953295383181355, 0.06822781720108054]
          orientation: [0, 0, -0.100273147139003, 0.9949599469138644]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_top
      primitive_poses:
        - position: [1.110498319627261, -0.1953295383181355, 0.3682278172010806]
          orientation: [0, 0, -0.100273147139003, 0.9949599469138644]
    - primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      primitive_poses:
        - position: [1.010730554472952, -0.6852748342809752, 0.2182278172010804]
          orientation: [0, 0, -0.100273147139003, 0.9949599469138644]
      id: side_left
    - id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.100273147139003, 0.9949599469138644]
          position: [1.210266084781569, 0.2946157576447044, 0.2182278172010804]
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]