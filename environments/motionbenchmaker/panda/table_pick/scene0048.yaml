robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.6627868872414776, -0.6389970176819448, 0.3920362866810903]
          orientation: [0, 0, -0.3951698772344055, 0.9186080601249615]
    - primitive_poses:
        - orientation: [0, 0, -0.2580320024299759, 0.9661363701475983]
          position: [0.8523126821897216, -0.2167145931988951, 0.4420362866810902]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.2546479404507542, 0.9670338289967881]
          position: [1.029427622794406, -1.061062994357679, 0.4420362866810902]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [0.6664025144488027, -0.8942212802440415, 0.4920362866810902]
          orientation: [0, 0, -0.3910021467846919, 0.920389765919723]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.2772411076207306, 0.9608003789785007]
          position: [0.6374181117261806, -0.3786685671718171, 0.4920362866810902]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - orientation: [-0, -0, -0.9227989964435724, 0.3852817308966724]
          position: [0.3330110142001431, -0.6289720982223908, 0.4920362866810902]
    - primitive_poses:
        - orientation: [0, 0, -0.3464586812169019, 0.9380652334509819]
          position: [1.024186802622627, -0.6355722300952349, 0.4920362866810902]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.3951698772344054, 0.9186080601249615]
          position: [1.692531016565153, -0.518670094607823, -0.05796371331890984]
    - primitive_poses:
        - orientation: [0, 0, -0.3951698772344054, 0.9186080601249615]
          position: [1.073617633937372, 0.1347411272151866, -0.05796371331890984]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, -0.3951698772344054, 0.9186080601249615]
          position: [0.4583098197883573, -1.687728706238076, -0.05796371331890984]
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.3951698772344054, 0.9186080601249615]
          position: [-0.1606035628394237, -1.034317484415066, -0.05796371331890984]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3951698772344054, 0.9186080601249615]
          position: [0.7659637268628648, -0.7764937895114447, 0.2920362866810902]
      id: table_top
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