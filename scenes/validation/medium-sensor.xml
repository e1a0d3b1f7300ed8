<?xml version="1.0" encoding="utf-8"?>
<!-- The camera inside a medium: a thin grey fog fills a large null sphere around the
     whole scene and is the sensor's medium too, so camera rays start in it and rays
     that leave the sphere reach the environment. A diffuse ball and a rectangle lamp
     sit in the fog. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="volpath"/>

    <medium type="homogeneous" id="fog">
        <float name="albedo" value="0.8"/>
        <float name="sigma_t" value="0.25"/>
    </medium>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4.5" target="0, 0.6, 0" up="0, 1, 0"/>
        </transform>
        <ref id="fog"/>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <emitter type="constant">
        <rgb name="radiance" value="0.5, 0.55, 0.6"/>
    </emitter>
    <shape type="sphere" id="atmosphere">
        <float name="radius" value="7"/>
        <bsdf type="null"/>
        <ref name="interior" id="fog"/>
    </shape>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="0" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.4, 0.3"/></bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world"><scale value="0.5"/><rotate x="1" angle="90"/><translate value="0.5, 2.2, 0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="6, 6, 6"/></emitter>
    </shape>
</scene>
