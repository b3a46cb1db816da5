name: ""
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6064883346562542, 0.9638334884548858, 0.1499214505888983]
          orientation: [0, 0, 0.447191719457651, 0.8944381286866686]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.4281030854741213, 0.8476268876653729, 0.1499214505888983]
          orientation: [0, 0, 0.447191719457651, 0.8944381286866686]
    - primitive_poses:
        - position: [0.08334120780590032, 0.8562154750854972, 0.1499214505888983]
          orientation: [0, 0, 0.447191719457651, 0.8944381286866686]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, 0.447191719457651, 0.8944381286866686]
          position: [0.6801050138564899, 1.033619938425871, 0.06992145058889826]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.447191719457651, 0.8944381286866686]
          position: [0.6801050138564899, 1.033619938425871, 0.3699214505888983]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_top
    - primitive_poses:
        - orientation: [0, 0, 0.447191719457651, 0.8944381286866686]
          position: [1.080090338572365, 0.7336003723773618, 0.2199214505888982]
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.447191719457651, 0.8944381286866686]
          position: [0.2801196891406149, 1.333639504474381, 0.2199214505888982]
      id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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