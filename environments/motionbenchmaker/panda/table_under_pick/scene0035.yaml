robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.5373602907139829, 0.7336313354860989, 0.2807485574397007]
          orientation: [0, 0, 0.3871399577865451, 0.9220209613045856]
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - position: [0.1622992285771501, 0.8947490812706771, 0.3307485574397007]
          orientation: [0, 0, 0.9036265040240999, 0.4283213060602792]
    - primitive_poses:
        - orientation: [0, 0, 0.8379964516319452, 0.5456756793666624]
          position: [0.8808769267270808, 1.215221785058292, 0.3307485574397007]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.7667562724532515, 0.7047494202877576, 0.3807485574397007]
          orientation: [0, 0, 0.8699497968894024, 0.4931402953441216]
      id: Object2
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, -0.2011469743954822, 0.9795610724664099]
          position: [0.2395170179964108, 0.7462492678705421, 0.3807485574397007]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.8592007849521431, 0.5116385551711491]
          position: [0.5637935279461452, 0.3704570904010926, 0.3807485574397007]
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - position: [0.5554047841029079, 1.001783575138297, 0.3807485574397007]
          orientation: [0, 0, 0.836703516644003, 0.547656119508911]
    - primitive_poses:
        - orientation: [0, 0, 0.3871399577865451, 0.9220209613045856]
          position: [0.3846991632397183, 1.819972334980716, -0.1692514425602993]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.2455216123133394, 1.177460254112735, -0.1692514425602993]
          orientation: [0, 0, 0.3871399577865451, 0.9220209613045856]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3871399577865451, 0.9220209613045856]
          position: [1.598333093768126, 0.6295553144916076, -0.1692514425602993]
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3871399577865451, 0.9220209613045856]
          position: [0.9681123182150685, -0.01295676637637319, -0.1692514425602993]
      id: table_leg_right_front
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - position: [0.6764057407273936, 0.9035077843021716, 0.1807485574397006]
          orientation: [0, 0, 0.3871399577865451, 0.9220209613045856]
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
robot_model_name: panda
name: ""