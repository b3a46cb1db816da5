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
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.4763833707075912, 0.3685115236063425, -0.3884221753132042]
          orientation: [0, 0, 0.2154087319814087, 0.9765239772715064]
    - primitive_poses:
        - orientation: [0, 0, 0.2154087319814087, 0.9765239772715064]
          position: [0.5276155139871108, 0.2580353884710035, -0.4984221753132043]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [0.8451348687174238, 0.4052816426564515, -0.1384221753132042]
          orientation: [0, 0, 0.2154087319814087, 0.9765239772715064]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.6183353296243431, 0.300105746809703, 0.4115778246867958]
          orientation: [-0.08248236942681345, 0.3739217565906346, 0.1989914082255238, 0.9020984414875883]
      id: side_cap
    - primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2154087319814087, 0.9765239772715064]
          position: [0.2100961592567977, 0.1107891342855555, -0.2384221753132043]
      id: side_front
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      primitive_poses:
        - position: [0.6748617681725588, -0.05948396625930964, -0.1384221753132042]
          orientation: [0, 0, 0.2154087319814087, 0.9765239772715064]
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.2154087319814087, 0.9765239772715064]
          position: [0.3803692598016628, 0.5755547432013166, -0.1384221753132042]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]