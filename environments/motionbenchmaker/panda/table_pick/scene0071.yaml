fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5484716591235299, 0.722965652488189, 0.2003543500699398]
          orientation: [0, 0, 0.3983304945025072, 0.9172419621612325]
    - id: Cube
      primitive_poses:
        - position: [0.3293121721379015, 0.9550695187537435, 0.2503543500699397]
          orientation: [0, 0, 0.448806456805372, 0.893628985837975]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.5735014247917942, 0.8192045628301773]
          position: [0.8647954812302268, 1.074412830064591, 0.2503543500699397]
      id: Object1
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.9406400730091075, 0.7554543221266049, 0.3003543500699397]
          orientation: [0, 0, -0.2585217402363132, 0.966005439852793]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.2514118557017262, 0.6871513486902643, 0.3003543500699397]
          orientation: [0, 0, 0.8274205310059978, 0.5615828210244261]
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.009527154114961425, 0.9999546156373647]
          position: [0.6717704802927611, 0.4652290347798322, 0.3003543500699397]
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.2359561659083118, 0.9717636995534713]
          position: [0.582625905389905, 1.020913910951909, 0.3003543500699397]
    - primitive_poses:
        - position: [0.4213203954118364, 1.777544327663813, -0.2496456499300603]
          orientation: [0, 0, 0.3983304945025072, 0.9172419621612325]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.1930786754570622, 1.119886527804772, -0.2496456499300603]
          orientation: [0, 0, 0.3983304945025072, 0.9172419621612325]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.663562906256691, 0.6170127493558936, -0.2496456499300603]
          orientation: [0, 0, 0.3983304945025072, 0.9172419621612325]
    - primitive_poses:
        - position: [1.049163835387793, -0.04064505050314728, -0.2496456499300603]
          orientation: [0, 0, 0.3983304945025072, 0.9172419621612325]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3983304945025072, 0.9172419621612325]
          position: [0.7352421153998148, 0.8684496385803328, 0.1003543500699397]
      id: table_top
name: ""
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