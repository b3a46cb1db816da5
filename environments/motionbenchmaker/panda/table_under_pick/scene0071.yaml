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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.4055218398349226, 0.9140853556517025]
          position: [0.7030416286184167, -0.5526879225173019, 0.3577549324754474]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.015903515756344, -0.2001952003431857, 0.4077549324754474]
          orientation: [0, 0, 0.1713870925297323, 0.9852037680166499]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [-0, -0, -0.8693108174857717, 0.4942658218026201]
          position: [1.089057115296567, -0.8164222512376524, 0.4077549324754474]
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.2143680392474719, 0.9767529594268933]
          position: [0.7231948548286894, -0.8609791523832159, 0.4577549324754474]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - orientation: [0, 0, 0.2998329016137825, 0.9539917353467272]
          position: [0.7117372453850743, -0.334554517020814, 0.4577549324754474]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - id: Object4
      primitive_poses:
        - position: [0.4860132049516279, -0.5335250028205251, 0.4577549324754474]
          orientation: [0, 0, -0.4666529857340628, 0.8844404959665091]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: Object5
      primitive_poses:
        - position: [1.039798564639314, -0.5169175185700494, 0.4577549324754474]
          orientation: [0, 0, 0.2864708630585593, 0.9580889544392442]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.4055218398349226, 0.9140853556517025]
          position: [1.810970732029471, -0.4834268116741878, -0.09224506752455264]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - position: [1.206977064679052, 0.1838000236678806, -0.09224506752455264]
          orientation: [0, 0, -0.4055218398349226, 0.9140853556517025]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - position: [0.5506533763833421, -1.624303738891646, -0.09224506752455264]
          orientation: [0, 0, -0.4055218398349226, 0.9140853556517025]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.4055218398349226, 0.9140853556517025]
          position: [-0.05334029096707699, -0.9570769035495774, -0.09224506752455264]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.878815220531197, -0.7202518576118826, 0.2577549324754473]
          orientation: [0, 0, -0.4055218398349226, 0.9140853556517025]
      id: table_top
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]