robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.3259721268440222, -0.8225889963199996, 0.359619053262884]
          orientation: [0, 0, -0.6071468075784123, 0.7945896765295548]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.6430324193594927, -0.7345112607180074, 0.4096190532628839]
          orientation: [-0, -0, -0.9890326973457494, 0.1476967284031418]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, -0.7498218369995366, 0.6616397907915158]
          position: [0.5075181990956706, -1.328000860923872, 0.4096190532628839]
      id: Object1
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.1539230672856529, -1.154319321765146, 0.459619053262884]
          orientation: [0, 0, -0.8319034337132614, 0.5549204240033756]
      id: Object2
    - primitive_poses:
        - position: [0.4252007087327315, -0.4909162149432835, 0.459619053262884]
          orientation: [0, 0, 0.05594235511707595, 0.9984340002744072]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - id: Object4
      primitive_poses:
        - position: [0.08748083561880826, -0.6054863107392635, 0.459619053262884]
          orientation: [0, 0, -0.6960529809183242, 0.7179904231636488]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - orientation: [-0, -0, -0.9854195576512897, 0.1701419859950405]
          position: [0.631308565348199, -0.9914195131729456, 0.459619053262884]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - position: [1.306987669955567, -1.233606562555693, -0.09038094673711602]
          orientation: [0, 0, -0.6071468075784122, 0.7945896765295548]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - position: [1.070516712670351, -0.3652279087642644, -0.09038094673711602]
          orientation: [0, 0, -0.6071468075784122, 0.7945896765295548]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6071468075784122, 0.7945896765295548]
          position: [-0.3332831205393527, -1.680273926316658, -0.09038094673711602]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6071468075784122, 0.7945896765295548]
          position: [-0.5697540778245694, -0.8118952725252292, -0.09038094673711602]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6071468075784122, 0.7945896765295548]
          position: [0.368616796065499, -1.022750917540461, 0.2596190532628839]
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
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world