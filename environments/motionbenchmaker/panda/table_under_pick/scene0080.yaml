name: ""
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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.3522197631390228, 0.9359173245828344]
          position: [0.6085419615033638, 0.6547380880571294, 0.3570016231382003]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - position: [0.2927975051204986, 0.9583783031679687, 0.4070016231382002]
          orientation: [0, 0, -0.236481318623272, 0.9716360357367354]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - position: [0.9640301143947444, 1.127734908324219, 0.4070016231382002]
          orientation: [0, 0, 0.729963896217053, 0.6834857059365758]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4254399013654138, 0.9049866796401961]
          position: [0.9306367192513634, 0.7436378889173039, 0.4570016231382003]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.2840398757510781, 0.6806952133800183, 0.4570016231382003]
          orientation: [0, 0, -0.2643366902043752, 0.9644304610555373]
      id: Object3
    - primitive_poses:
        - orientation: [0, 0, 0.7941720489605693, 0.6076929789373666]
          position: [0.6177202057236006, 0.3405750757660766, 0.4570016231382003]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - orientation: [0, 0, 0.1391031527309826, 0.9902778968048822]
          position: [0.591285366062707, 0.9675112319137353, 0.4570016231382003]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitive_poses:
        - position: [0.5482227341342945, 1.769298615564511, -0.09299837686179979]
          orientation: [0, 0, 0.3522197631390228, 0.9359173245828344]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.3522197631390228, 0.9359173245828344]
          position: [-0.1284714950834289, 1.175931174476418, -0.09299837686179979]
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.669027900634026, 0.491098404819923, -0.09299837686179979]
          orientation: [0, 0, 0.3522197631390228, 0.9359173245828344]
    - id: table_leg_right_front
      primitive_poses:
        - position: [0.9923336714163022, -0.10226903626817, -0.09299837686179979]
          orientation: [0, 0, 0.3522197631390228, 0.9359173245828344]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.3522197631390228, 0.9359173245828344]
          position: [0.7702782027752985, 0.8335147896481708, 0.2570016231382002]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world