fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.3528771631166938, 0.9356696573848668]
          position: [0.6783673937815782, 0.6044475043665271, 0.290814340369749]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.6852220364467196, 0.7283342369872572]
          position: [0.3762122988209545, 0.8015002269229338, 0.3408143403697489]
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.7483589221744786, 0.663293994848327]
          position: [1.141368825610713, 0.8625345134334215, 0.3408143403697489]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [1.005190561160362, 0.5489217045214818, 0.3908143403697489]
          orientation: [0, 0, 0.1622028733998614, 0.9867574311150782]
      id: Object2
    - id: Object3
      primitive_poses:
        - position: [0.3218575809394606, 0.6253613131957008, 0.3908143403697489]
          orientation: [0, 0, 0.8721812369216134, 0.4891828798740653]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.6634660737555005, 0.3289136303219554, 0.3908143403697489]
          orientation: [0, 0, 0.5987784665841244, 0.8009146945556465]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.002737433568053782, 0.999996253221711]
          position: [0.7168813361069288, 0.961322860061868, 0.3908143403697489]
      id: Object5
    - primitive_poses:
        - orientation: [0, 0, 0.3528771631166939, 0.9356696573848668]
          position: [0.6631977670134428, 1.671066589071914, -0.1591856596302511]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.3528771631166939, 0.9356696573848668]
          position: [-0.01266210693784303, 1.0767489713097, -0.1591856596302511]
    - primitive_poses:
        - position: [1.785797711675401, 0.3944423827194854, -0.1591856596302511]
          orientation: [0, 0, 0.3528771631166939, 0.9356696573848668]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - position: [1.109937837724115, -0.199875235042728, -0.1591856596302511]
          orientation: [0, 0, 0.3528771631166939, 0.9356696573848668]
    - primitive_poses:
        - position: [0.8865678023687791, 0.7355956770145929, 0.1908143403697488]
          orientation: [0, 0, 0.3528771631166939, 0.9356696573848668]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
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
name: ""