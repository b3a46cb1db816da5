fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.4002536630621167, 0.781999421951504, 0.3413841558885972]
          orientation: [0, 0, 0.4600731186347257, 0.8878810311689947]
    - id: Cube
      primitive_poses:
        - position: [0.001893536707468169, 0.878759447386677, 0.3913841558885972]
          orientation: [0, 0, 0.6241776385803298, 0.7812824556434651]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.6537140985627503, 0.756741618612516]
          position: [0.5959655831609044, 1.260110818087553, 0.3913841558885972]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.6885103999441228, 0.8026834569953452, 0.4413841558885972]
          orientation: [0, 0, -0.2421240992277251, 0.970245288869347]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.1483214747951423, 0.9889391994023666]
          position: [0.04612795557314797, 0.7714686607357224, 0.4413841558885972]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.4743738694450363, 0.5557781143773025, 0.4413841558885972]
          orientation: [0, 0, 0.4495054929397967, 0.8932775670624167]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - position: [0.3593864592339874, 1.001102751036885, 0.4413841558885972]
          orientation: [0, 0, 0.7986002258812273, 0.6018618439662483]
    - primitive_poses:
        - position: [0.08256979666855238, 1.856305630027169, -0.1086158441114028]
          orientation: [0, 0, 0.4600731186347258, 0.8878810311689947]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.4364291092489392, 1.121023279051405, -0.1086158441114028]
          orientation: [0, 0, 0.4600731186347258, 0.8878810311689947]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [1.471436459622773, 0.8759743632941299, -0.1086158441114028]
          orientation: [0, 0, 0.4600731186347258, 0.8878810311689947]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.4600731186347258, 0.8878810311689947]
          position: [0.9524375537052818, 0.1406920123183657, -0.1086158441114028]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - position: [0.5175036751869172, 0.9984988211727677, 0.2413841558885971]
          orientation: [0, 0, 0.4600731186347258, 0.8878810311689947]
      id: table_top
robot_model_name: panda