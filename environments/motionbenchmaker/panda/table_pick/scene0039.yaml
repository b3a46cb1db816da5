name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.2284374753610276, 0.9735585857310695]
          position: [0.860775216062178, -0.2290700119941431, 0.3263658872499201]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.3146299913044776, 0.9492143954722476]
          position: [0.9572311098930726, 0.262432879588305, 0.37636588724992]
    - primitive_poses:
        - position: [1.365612322298129, -0.5074176984463217, 0.37636588724992]
          orientation: [0, 0, -0.5008798138522446, 0.8655168467888658]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.9091739578731787, -0.4099922485304054, 0.4263658872499201]
          orientation: [0, 0, 0.1041312922869653, 0.9945635595408906]
    - primitive_poses:
        - orientation: [0, 0, -0.214607279726017, 0.9767004225905705]
          position: [0.8273604443911716, 0.09883564174769792, 0.4263658872499201]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.1376753693018463, 0.9904774064498394]
          position: [0.5482469715553567, -0.399373035662575, 0.4263658872499201]
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [1.160614219608862, -0.09163604773023554, 0.4263658872499201]
          orientation: [0, 0, -0.06662969878672841, 0.9977777724722023]
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.2284374753610276, 0.9735585857310693]
          position: [1.832817363352248, 0.226012682083645, -0.12363411275008]
    - primitive_poses:
        - position: [1.026747987621024, 0.6263277598764695, -0.12363411275008]
          orientation: [0, 0, -0.2284374753610276, 0.9735585857310693]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - primitive_poses:
        - position: [1.076666660854691, -1.296562805408667, -0.12363411275008]
          orientation: [0, 0, -0.2284374753610276, 0.9735585857310693]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - primitive_poses:
        - orientation: [0, 0, -0.2284374753610276, 0.9735585857310693]
          position: [0.2705972851234667, -0.8962477276158421, -0.12363411275008]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2284374753610276, 0.9735585857310693]
          position: [1.051707324237857, -0.3351175227660986, 0.22636588724992]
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