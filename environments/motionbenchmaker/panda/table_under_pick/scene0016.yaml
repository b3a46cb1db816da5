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
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.4452115970511192, 0.8042325537754148, 0.3087370490239957]
          orientation: [0, 0, 0.5041082190344739, 0.8636404943620296]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.4481697200846999, 0.8939484895670453]
          position: [0.0648821086391469, 0.9056279555384534, 0.3587370490239957]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.9155406290451303, 0.4022255046210361]
          position: [0.6024652961760124, 1.227525676703295, 0.3587370490239957]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.7879545211712725, 0.8468778286587686, 0.4087370490239957]
          orientation: [0, 0, 0.7980233917214982, 0.602626473252973]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.1909252273001129, 0.9816045831089014]
          position: [0.2099710554920081, 0.6465675471757472, 0.4087370490239957]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - position: [0.5230288576318829, 0.4619439557029074, 0.4087370490239957]
          orientation: [0, 0, 0.6452390934571908, 0.763980701506617]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.4038667294497216, 0.9148178315072272]
          position: [0.3892893910935697, 1.160952816971476, 0.4087370490239957]
    - primitive_poses:
        - position: [0.02142335286688307, 1.800706405766463, -0.1412629509760043]
          orientation: [0, 0, 0.5041082190344739, 0.8636404943620296]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.4211514734365205, 1.017043517068452, -0.1412629509760043]
          orientation: [0, 0, 0.5041082190344739, 0.8636404943620296]
    - primitive_poses:
        - position: [1.501675475963127, 0.9647317338600343, -0.1412629509760043]
          orientation: [0, 0, 0.5041082190344739, 0.8636404943620296]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.059100649659724, 0.1810688451620225, -0.1412629509760043]
          orientation: [0, 0, 0.5041082190344739, 0.8636404943620296]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - position: [0.5402620012633033, 0.9908876254642431, 0.2087370490239956]
          orientation: [0, 0, 0.5041082190344739, 0.8636404943620296]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
robot_model_name: panda