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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.09012633960700595, 1.245163022328782, 0.6799999999999999]
          orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
    - primitive_poses:
        - orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
          position: [-0.1936050751822661, 1.063439168092089, 0.6799999999999999]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.05487241563408396, 0.8025639680146284, 0.6799999999999999]
          orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3178246248974119, 1.153419034138512, 0.08000000000000007]
          orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4330835895756068, 0.9225033143716115, 0.08000000000000007]
          orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
      id: Can5
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.537981118315869, 0.6939177752858099, 0.08000000000000007]
          orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.393481491788426, 1.136404580671062, 0.3800000000000001]
          orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
    - primitive_poses:
        - position: [-0.01426102849903499, 1.023106531249596, 0.3800000000000001]
          orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
          position: [-0.121703958891504, 0.8422741837726324, 0.3800000000000001]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - position: [0.2946020669590252, 1.261139129583246, 0]
          orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
    - primitive_poses:
        - orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
          position: [0.2946020669590252, 1.261139129583246, 0.3]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
          position: [0.2946020669590252, 1.261139129583246, 0.6000000000000001]
      id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
          position: [0.2946020669590252, 1.261139129583246, 0.9000000000000001]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.7824184606989629, 1.151434225415009, 0.12]
          orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.6247360209174455, 0.7808360289895933]
          position: [-0.1932143267809124, 1.370844033751483, 0.12]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box