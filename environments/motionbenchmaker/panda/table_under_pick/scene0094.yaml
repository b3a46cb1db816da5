world:
  collision_objects:
    - primitive_poses:
        - position: [0.3235072198793603, 0.8483333470860109, 0.280281250612482]
          orientation: [0, 0, 0.5169496333957987, 0.8560158155851733]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitive_poses:
        - position: [-0.05118729474812944, 0.9894543715621831, 0.3302812506124819]
          orientation: [0, 0, 0.0257674499929489, 0.999667964136523]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - position: [0.5232338861518729, 1.26642324140588, 0.3302812506124819]
          orientation: [0, 0, 0.01954822967842708, 0.9998089151015005]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.3258966961579782, 0.9454053857649185]
          position: [0.4786719567321286, 0.9243393271039165, 0.380281250612482]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.01582608981062328, 0.8398139201454279, 0.380281250612482]
          orientation: [0, 0, 0.8100119896729371, 0.5864133154918038]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [0.4776617856810343, 0.6632554035842486, 0.380281250612482]
          orientation: [0, 0, 0.282370513544565, 0.9593054222095164]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.08582811602880057, 0.9963099590483609]
          position: [0.1849782075007791, 1.223766657704052, 0.380281250612482]
    - id: table_leg_left_back
      primitive_poses:
        - position: [-0.1113005958297299, 1.850665330553948, -0.1697187493875181]
          orientation: [0, 0, 0.5169496333957987, 0.8560158155851733]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.5169496333957987, 0.8560158155851733]
          position: [-0.5302741335872387, 1.054134618867978, -0.1697187493875181]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.393257415132657, 1.05927087034532, -0.1697187493875181]
          orientation: [0, 0, 0.5169496333957987, 0.8560158155851733]
    - primitive_poses:
        - position: [0.9742838773751483, 0.2627401586593505, -0.1697187493875181]
          orientation: [0, 0, 0.5169496333957987, 0.8560158155851733]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.4314916407727093, 1.056702744606649, 0.1802812506124819]
          orientation: [0, 0, 0.5169496333957987, 0.8560158155851733]
      id: table_top
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world