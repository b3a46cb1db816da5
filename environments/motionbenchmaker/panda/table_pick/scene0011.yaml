fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.02061928224989407, 0.870074451339677, 0.344721118584447]
          orientation: [0, 0, 0.6390130638300053, 0.769195881589722]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.05509712118781666, 0.998480999937813]
          position: [-0.4699615493565458, 0.8121112443557442, 0.394721118584447]
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.7359164323129729, 0.677072377705475]
          position: [0.06270428115036486, 1.388113265412192, 0.394721118584447]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitive_poses:
        - position: [0.278770469594813, 1.018447948060787, 0.444721118584447]
          orientation: [0, 0, 0.08349598213093681, 0.9965081138495513]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.5809441891904449, 0.8139433942516252]
          position: [-0.274163783784405, 0.7810096821970668, 0.444721118584447]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitive_poses:
        - position: [0.1655819229191024, 0.7095560420081533, 0.444721118584447]
          orientation: [0, 0, 0.2580444905938276, 0.9661330347701459]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - position: [-0.1152738097202359, 1.086629614228091, 0.444721118584447]
          orientation: [0, 0, 0.5181542392983423, 0.8552871940448753]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - position: [-0.6794765529863865, 1.665709395514118, -0.105278881415553]
          orientation: [0, 0, 0.6390130638300053, 0.769195881589722]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.8444687006446479, 0.7809622049499919, -0.105278881415553]
          orientation: [0, 0, 0.6390130638300053, 0.769195881589722]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6390130638300053, 0.769195881589722]
          position: [0.991712584745852, 1.354057561048514, -0.105278881415553]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.8267204370875908, 0.4693103704843874, -0.105278881415553]
          orientation: [0, 0, 0.6390130638300053, 0.769195881589722]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6390130638300053, 0.769195881589722]
          position: [0.07362194205060213, 1.067509882999253, 0.244721118584447]
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""