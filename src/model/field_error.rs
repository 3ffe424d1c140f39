//! The error of a scene object's check: the field it concerns and the message, so that a scene
//! file can point at the attribute. Shared by the objects (camera, light, material) and the field
//! tables (`fields`), which import the objects.

/// A value that makes no sense, found when checking a whole object, with the field it concerns so
/// that a scene file can point at the attribute.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct FieldError {
    /// The field's name as in the field tables (`fields`).
    pub field: &'static str,
    /// The whole message, naming the field.
    pub message: String,
}

impl FieldError {
    pub fn new(field: &'static str, message: impl Into<String>) -> Self {
        FieldError {
            field,
            message: message.into(),
        }
    }
}
